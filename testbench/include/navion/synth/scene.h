// A room-sized box with textured walls, floor and ceiling, and textured boxes at
// several depths. Surfaces are axis-aligned so that a ray costs a few slab tests.
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <vector>

#include <Eigen/Core>

#include "navion/synth/preset.h"
#include "navion/synth/texture.h"

namespace navion::synth {

struct FaceLook {
  int texture = 0;        // index into Scene::textures
  float inv_texel = 1.f;  // texels per metre
  float offset_u = 0.f, offset_v = 0.f;
  float light = 1.f;  // diffuse + ambient term of this face
};

// Axis-aligned box. Faces are ordered -x, +x, -y, +y, -z, +z (index 2 * axis + side).
struct Box {
  Eigen::Vector3f lo, hi;
  std::array<FaceLook, 6> faces;
};

struct Hit {
  double t = 0;     // ray parameter: for a ray (x, y, 1) in the camera frame, the depth Z
  int object = -1;  // -1 = the room, else index into Scene::objects
  int face = 0;     // 2 * axis + side
  Eigen::Vector3d point;
};

// Room and flight envelope: objects stand inside the room, outside the free zone.
struct SceneBounds {
  Eigen::Vector3f room_lo = Eigen::Vector3f(-5.0f, -4.0f, 0.0f);
  Eigen::Vector3f room_hi = Eigen::Vector3f(5.0f, 4.0f, 3.5f);
  Eigen::Vector2f free_lo = Eigen::Vector2f(-2.6f, -2.1f);  // horizontal, kept free of objects
  Eigen::Vector2f free_hi = Eigen::Vector2f(2.6f, 2.1f);

  // The standard room around a path's bounding box [lo, hi]: the free zone is the box
  // grown by kFreeMargin, the room at least the standard one and kWallMargin beyond the
  // free zone, centred on it; the floor at most at 0 and kFloorMargin below the path,
  // the ceiling at least 3.5 m above the floor and kCeilingMargin above the path.
  static constexpr float kFreeMargin = 0.5f, kWallMargin = 2.4f, kFloorMargin = 0.1f,
                         kCeilingMargin = 1.0f;
  static SceneBounds around(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi);
};

struct Scene {
  Box room;                  // seen from inside
  std::vector<Box> objects;  // seen from outside
  std::vector<Texture> textures;
  Eigen::Vector3f lamp = Eigen::Vector3f(0.f, 0.f, 3.f);  // point light position
  float lamp_power = 0.6f;                                // relative to the ambient/diffuse term
  float lamp_inv_r2 = 0.1f;                               // falloff 1 / (1 + |p - lamp|^2 * inv_r2)

  // The standard room (SceneBounds' defaults).
  static constexpr float kHalfX = 5.0f, kHalfY = 4.0f, kHeight = 3.5f;
  // Its flight envelope kept free of objects (|x| <= kFreeX, |y| <= kFreeY).
  static constexpr float kFreeX = 2.6f, kFreeY = 2.1f;

  static Scene generate(std::uint64_t seed, const Preset& preset, const SceneBounds& bounds = {});

  // Textures of the preset's low-texture and repeated-texture surfaces (Scene::textures).
  static constexpr int kPlainTexture = 3, kBrickTexture = 4;
  // Faces (room and objects) showing texture `texture`.
  int faces_with(int texture) const;

  // Nearest surface along origin + t * dir, t > 0 (double precision; used by tests).
  std::optional<Hit> intersect(const Eigen::Vector3d& origin, const Eigen::Vector3d& dir) const;
  // Albedo-times-light shading of a surface point on a face (no global gain, no lamp).
  const FaceLook& look(int object, int face) const {
    return object < 0
               ? room.faces[static_cast<std::size_t>(face)]
               : objects[static_cast<std::size_t>(object)].faces[static_cast<std::size_t>(face)];
  }
};

}  // namespace navion::synth
