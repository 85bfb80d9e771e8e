#include "navion/synth/scene.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "navion/synth/random.h"

namespace navion::synth {
namespace {

constexpr int kWallTex = 0, kFloorTex = 1, kObjectTex = 2;

float face_light(int face, bool room) {
  // Visible-side normal: outward for objects, inward for the room.
  static const Eigen::Vector3f L = Eigen::Vector3f(0.3f, 0.5f, 1.0f).normalized();
  Eigen::Vector3f n = Eigen::Vector3f::Zero();
  n[face >> 1] = (face & 1) ? 1.f : -1.f;
  if (room) n = -n;
  return 0.45f + 0.55f * std::max(0.f, n.dot(L));
}

FaceLook make_look(Rng& rng, int texture, float texel_m, int face, bool room) {
  FaceLook f;
  f.texture = texture;
  f.inv_texel = static_cast<float>(1.0 / (texel_m * rng.uniform(0.85, 1.15)));
  f.offset_u = static_cast<float>(rng.uniform(4096, 8192));
  f.offset_v = static_cast<float>(rng.uniform(4096, 8192));
  f.light = face_light(face, room);
  return f;
}

bool overlaps(const Box& a, const Box& b, float gap) {
  for (int k = 0; k < 3; ++k)
    if (a.hi[k] + gap <= b.lo[k] || b.hi[k] + gap <= a.lo[k]) return false;
  return true;
}

}  // namespace

SceneBounds SceneBounds::around(const Eigen::Vector3d& lo, const Eigen::Vector3d& hi) {
  SceneBounds b;
  const SceneBounds standard;
  for (int k = 0; k < 2; ++k) {
    b.free_lo[k] = static_cast<float>(lo[k]) - kFreeMargin;
    b.free_hi[k] = static_cast<float>(hi[k]) + kFreeMargin;
    const float centre = 0.5f * (b.free_lo[k] + b.free_hi[k]);
    const float half = std::max(0.5f * (standard.room_hi[k] - standard.room_lo[k]),
                                0.5f * (b.free_hi[k] - b.free_lo[k]) + kWallMargin);
    b.room_lo[k] = centre - half;
    b.room_hi[k] = centre + half;
  }
  b.room_lo.z() = std::min(0.0f, static_cast<float>(lo.z()) - kFloorMargin);
  b.room_hi.z() = std::max(b.room_lo.z() + standard.room_hi.z() - standard.room_lo.z(),
                           static_cast<float>(hi.z()) + kCeilingMargin);
  return b;
}

int Scene::faces_with(int texture) const {
  int n = 0;
  for (const FaceLook& f : room.faces) n += f.texture == texture;
  for (const Box& b : objects)
    for (const FaceLook& f : b.faces) n += f.texture == texture;
  return n;
}

Scene Scene::generate(std::uint64_t seed, const Preset& preset, const SceneBounds& bounds) {
  Scene s;
  Rng rng(hash_combine(seed, 0x5CE7E));
  s.textures.push_back(
      Texture::generate(rng.next(), TextureKind::kWall, preset.texture_detail, 1024));
  s.textures.push_back(
      Texture::generate(rng.next(), TextureKind::kFloor, preset.texture_detail, 1024));
  s.textures.push_back(
      Texture::generate(rng.next(), TextureKind::kObject, preset.texture_detail, 512));

  s.room.lo = bounds.room_lo;
  s.room.hi = bounds.room_hi;
  const Eigen::Vector3f& rlo = bounds.room_lo;
  const Eigen::Vector3f& rhi = bounds.room_hi;
  const float height = rhi.z() - rlo.z();
  for (int f = 0; f < 6; ++f) {
    const bool floor = f == 4;
    s.room.faces[static_cast<std::size_t>(f)] =
        make_look(rng, floor ? kFloorTex : kWallTex, floor ? 0.008f : 0.007f, f, true);
  }

  const Box free_zone{Eigen::Vector3f(bounds.free_lo.x(), bounds.free_lo.y(), rlo.z() - 1.f),
                      Eigen::Vector3f(bounds.free_hi.x(), bounds.free_hi.y(), rhi.z() + 1.f),
                      {}};
  for (int attempt = 0; attempt < 2000 && static_cast<int>(s.objects.size()) < preset.objects;
       ++attempt) {
    Box b;
    const bool pillar = rng.uniform() < 0.25;
    const float sx = static_cast<float>(rng.uniform(0.35, pillar ? 0.6 : 1.4));
    const float sy = static_cast<float>(rng.uniform(0.35, pillar ? 0.6 : 1.2));
    const float sz = pillar ? height : static_cast<float>(rng.uniform(0.3, 2.0));
    const float cx = static_cast<float>(rng.uniform(rlo.x() + sx / 2, rhi.x() - sx / 2));
    const float cy = static_cast<float>(rng.uniform(rlo.y() + sy / 2, rhi.y() - sy / 2));
    b.lo = Eigen::Vector3f(cx - sx / 2, cy - sy / 2, rlo.z());
    b.hi = Eigen::Vector3f(cx + sx / 2, cy + sy / 2, rlo.z() + sz);
    if (overlaps(b, free_zone, 0.f)) continue;
    bool clash = false;
    for (const Box& o : s.objects) clash = clash || overlaps(b, o, 0.15f);
    if (clash) continue;
    const int tex = rng.uniform() < 0.7 ? kObjectTex : kWallTex;
    for (int f = 0; f < 6; ++f)
      b.faces[static_cast<std::size_t>(f)] =
          make_look(rng, tex, tex == kObjectTex ? 0.005f : 0.007f, f, false);
    s.objects.push_back(b);
  }
  const Eigen::Vector3f centre = 0.5f * (rlo + rhi);
  s.lamp = Eigen::Vector3f(centre.x() + static_cast<float>(rng.uniform(-2, 2)),
                           centre.y() + static_cast<float>(rng.uniform(-1.5, 1.5)), rhi.z() - 0.3f);
  s.lamp_power = 0.5f;
  s.lamp_inv_r2 = 1.0f / 9.0f;

  // Low-texture and repeated-texture surfaces, from their own random stream so that
  // the rest of the scene does not depend on them: the ceiling first for plain paint
  // (as real ceilings are), then walls and whole objects drawn at random.
  if (preset.low_texture_surfaces > 0 || preset.repeated_texture_surfaces > 0) {
    Rng srng(hash_combine(seed, 0x5EA7ED));
    s.textures.push_back(Texture::generate(srng.next(), TextureKind::kPlain, 0.0, 1024));
    s.textures.push_back(Texture::generate(srng.next(), TextureKind::kBrick, 0.0, 1024));
    // Surfaces: -1..-6 the room's faces 0..5 (the floor, 4, is kept), 0.. the objects.
    std::vector<int> pool{-6};
    for (int f : {-1, -2, -3, -4}) pool.push_back(f);
    for (int b = 0; b < static_cast<int>(s.objects.size()); ++b) pool.push_back(b);
    std::size_t next = 0;
    auto take = [&](bool fixed_first) {
      if (next >= pool.size()) return std::optional<int>{};
      if (!fixed_first || next > 0) {
        const std::size_t j = next + static_cast<std::size_t>(srng.uniform_int(
                                         0, static_cast<int>(pool.size() - next) - 1));
        std::swap(pool[next], pool[j]);
      }
      return std::optional<int>{pool[next++]};
    };
    auto paint = [&](int surface, int texture, float texel_m) {
      if (surface < 0) {
        FaceLook& f = s.room.faces[static_cast<std::size_t>(-surface - 1)];
        f.texture = texture;
        f.inv_texel = 1.0f / texel_m;
      } else {
        for (FaceLook& f : s.objects[static_cast<std::size_t>(surface)].faces) {
          f.texture = texture;
          f.inv_texel = 1.0f / texel_m;
        }
      }
    };
    for (int k = 0; k < preset.low_texture_surfaces; ++k)
      if (const auto sfc = take(true)) paint(*sfc, kPlainTexture, 0.007f);
    for (int k = 0; k < preset.repeated_texture_surfaces; ++k)
      if (const auto sfc = take(false)) paint(*sfc, kBrickTexture, 0.007f);
  }
  return s;
}

std::optional<Hit> Scene::intersect(const Eigen::Vector3d& o, const Eigen::Vector3d& d) const {
  Hit h;
  h.t = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 3; ++k) {
    if (d[k] == 0) continue;
    const double t = ((d[k] > 0 ? room.hi[k] : room.lo[k]) - o[k]) / d[k];
    if (t > 0 && t < h.t) {
      h.t = t;
      h.object = -1;
      h.face = 2 * k + (d[k] > 0 ? 1 : 0);
    }
  }
  for (std::size_t b = 0; b < objects.size(); ++b) {
    double tn = -std::numeric_limits<double>::infinity(),
           tf = std::numeric_limits<double>::infinity();
    int axis = 0;
    for (int k = 0; k < 3; ++k) {
      const double lo = objects[b].lo[k], hi = objects[b].hi[k];
      if (d[k] == 0) {
        if (o[k] < lo || o[k] > hi) tf = -1;
        continue;
      }
      double t0 = (lo - o[k]) / d[k], t1 = (hi - o[k]) / d[k];
      if (t0 > t1) std::swap(t0, t1);
      if (t0 > tn) {
        tn = t0;
        axis = k;
      }
      tf = std::min(tf, t1);
    }
    if (tn <= tf && tn > 0 && tn < h.t) {
      h.t = tn;
      h.object = static_cast<int>(b);
      h.face = 2 * axis + (d[axis] > 0 ? 0 : 1);
    }
  }
  if (!std::isfinite(h.t)) return std::nullopt;
  h.point = o + h.t * d;
  return h;
}

}  // namespace navion::synth
