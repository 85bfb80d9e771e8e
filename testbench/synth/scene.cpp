#include "navion/synth/scene.h"

#include <algorithm>
#include <cmath>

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

Scene Scene::generate(std::uint64_t seed, const Preset& preset) {
  Scene s;
  Rng rng(hash_combine(seed, 0x5CE7E));
  s.textures.push_back(
      Texture::generate(rng.next(), TextureKind::kWall, preset.texture_detail, 1024));
  s.textures.push_back(
      Texture::generate(rng.next(), TextureKind::kFloor, preset.texture_detail, 1024));
  s.textures.push_back(
      Texture::generate(rng.next(), TextureKind::kObject, preset.texture_detail, 512));

  s.room.lo = Eigen::Vector3f(-kHalfX, -kHalfY, 0.f);
  s.room.hi = Eigen::Vector3f(kHalfX, kHalfY, kHeight);
  for (int f = 0; f < 6; ++f) {
    const bool floor = f == 4;
    s.room.faces[static_cast<std::size_t>(f)] =
        make_look(rng, floor ? kFloorTex : kWallTex, floor ? 0.008f : 0.007f, f, true);
  }

  const Box free_zone{
      Eigen::Vector3f(-kFreeX, -kFreeY, -1.f), Eigen::Vector3f(kFreeX, kFreeY, kHeight + 1.f), {}};
  for (int attempt = 0; attempt < 2000 && static_cast<int>(s.objects.size()) < preset.objects;
       ++attempt) {
    Box b;
    const bool pillar = rng.uniform() < 0.25;
    const float sx = static_cast<float>(rng.uniform(0.35, pillar ? 0.6 : 1.4));
    const float sy = static_cast<float>(rng.uniform(0.35, pillar ? 0.6 : 1.2));
    const float sz = pillar ? kHeight : static_cast<float>(rng.uniform(0.3, 2.0));
    const float cx = static_cast<float>(rng.uniform(-kHalfX + sx / 2, kHalfX - sx / 2));
    const float cy = static_cast<float>(rng.uniform(-kHalfY + sy / 2, kHalfY - sy / 2));
    b.lo = Eigen::Vector3f(cx - sx / 2, cy - sy / 2, 0.f);
    b.hi = Eigen::Vector3f(cx + sx / 2, cy + sy / 2, sz);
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
  s.lamp = Eigen::Vector3f(static_cast<float>(rng.uniform(-2, 2)),
                           static_cast<float>(rng.uniform(-1.5, 1.5)), 3.2f);
  s.lamp_power = 0.5f;
  s.lamp_inv_r2 = 1.0f / 9.0f;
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
