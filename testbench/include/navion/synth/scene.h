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

struct Scene {
  Box room;                  // seen from inside
  std::vector<Box> objects;  // seen from outside
  std::vector<Texture> textures;
  Eigen::Vector3f lamp = Eigen::Vector3f(0.f, 0.f, 3.f);  // point light position
  float lamp_power = 0.6f;                                // relative to the ambient/diffuse term
  float lamp_inv_r2 = 0.1f;                               // falloff 1 / (1 + |p - lamp|^2 * inv_r2)

  static constexpr float kHalfX = 5.0f, kHalfY = 4.0f, kHeight = 3.5f;
  // Flight envelope kept free of objects (|x| <= kFreeX, |y| <= kFreeY).
  static constexpr float kFreeX = 2.6f, kFreeY = 2.1f;

  static Scene generate(std::uint64_t seed, const Preset& preset);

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
