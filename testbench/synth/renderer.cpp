#include "navion/synth/renderer.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <stdexcept>

#include "navion/synth/random.h"

namespace navion::synth {
namespace {

// Continuous, monotonic approximation of log2 (exponent plus a quadratic in the mantissa).
inline float log2_fast(float x) {
  const std::uint32_t bits = std::bit_cast<std::uint32_t>(x);
  const float e = static_cast<float>(static_cast<int>((bits >> 23) & 255u) - 127);
  const float m = std::bit_cast<float>((bits & 0x7FFFFFu) | 0x3F800000u) - 1.0f;
  return e + m * (1.3465f - 0.3465f * m);
}

// In-plane texture axes of a face perpendicular to axis a (walls: u horizontal, v = z).
constexpr int kAxisU[3] = {1, 0, 0};
constexpr int kAxisV[3] = {2, 2, 1};

}  // namespace

struct Renderer::BoxF {
  float lo[3], hi[3];  // relative to the camera centre
  int index;
};

struct Renderer::Frame {
  float c0[3], c1[3], c2[3];  // columns of R_w_c
  float o[3];                 // camera centre in world
  float room_lo[3], room_hi[3];
  std::vector<BoxF> boxes;
  float gain;
  float lamp[3];
};

Renderer::Renderer(const Scene& scene, const PinholeRadTan& camera, double vignetting)
    : scene_(scene), camera_(camera), rays_(RayTable::build(camera, vignetting)) {
  const std::size_t n =
      static_cast<std::size_t>(camera.width) * static_cast<std::size_t>(camera.height);
  sharp_.resize(n);
  depth_.resize(n);
  id_.resize(n);
  blurred_.resize(n);
  flow_u_.resize(n);
  flow_v_.resize(n);
}

// Casts the world ray through normalized camera coordinates (x, y) and shades the hit.
inline float Renderer::shade(const Frame& f, const BoxF* boxes, int nboxes, float x, float y,
                             float fp, float& z, std::uint8_t& id) const {
  const float d[3] = {f.c0[0] * x + f.c1[0] * y + f.c2[0], f.c0[1] * x + f.c1[1] * y + f.c2[1],
                      f.c0[2] * x + f.c1[2] * y + f.c2[2]};
  const float inv[3] = {1.0f / d[0], 1.0f / d[1], 1.0f / d[2]};
  // Room, seen from inside: the exit face.
  float t = (d[0] > 0 ? f.room_hi[0] : f.room_lo[0]) * inv[0];
  int face = d[0] > 0 ? 1 : 0;
  const float ty = (d[1] > 0 ? f.room_hi[1] : f.room_lo[1]) * inv[1];
  if (ty < t) {
    t = ty;
    face = d[1] > 0 ? 3 : 2;
  }
  const float tz = (d[2] > 0 ? f.room_hi[2] : f.room_lo[2]) * inv[2];
  if (tz < t) {
    t = tz;
    face = d[2] > 0 ? 5 : 4;
  }
  int object = -1;
  for (int bi = 0; bi < nboxes; ++bi) {
    const BoxF& b = boxes[bi];
    const float ax = b.lo[0] * inv[0], bx = b.hi[0] * inv[0];
    const float ay = b.lo[1] * inv[1], by = b.hi[1] * inv[1];
    const float az = b.lo[2] * inv[2], bz = b.hi[2] * inv[2];
    const float nx = std::min(ax, bx), ny = std::min(ay, by), nz = std::min(az, bz);
    const float fx = std::max(ax, bx), fy = std::max(ay, by), fz = std::max(az, bz);
    const float tn = std::max(nx, std::max(ny, nz));
    const float tf = std::min(fx, std::min(fy, fz));
    if (tn <= tf && tn > 1e-4f && tn < t) {
      t = tn;
      object = b.index;
      const int axis = tn == nx ? 0 : (tn == ny ? 1 : 2);
      face = 2 * axis + (d[axis] > 0 ? 0 : 1);
    }
  }
  return surface(f, d, t, object, face, fp, z, id);
}

inline float Renderer::surface(const Frame& f, const float* d, float t, int object, int face,
                               float fp, float& z, std::uint8_t& id) const {
  const FaceLook& look = scene_.look(object, face);
  const int axis = face >> 1;
  const float p[3] = {f.o[0] + t * d[0], f.o[1] + t * d[1], f.o[2] + t * d[2]};
  const float tu = p[kAxisU[axis]] * look.inv_texel + look.offset_u;
  const float tv = p[kAxisV[axis]] * look.inv_texel + look.offset_v;
  const float footprint = t * fp / std::sqrt(std::abs(d[axis]));
  const float lod = log2_fast(footprint * look.inv_texel);
  const float albedo = scene_.textures[static_cast<std::size_t>(look.texture)].sample(tu, tv, lod);
  const float lx = p[0] - f.lamp[0], ly = p[1] - f.lamp[1], lz = p[2] - f.lamp[2];
  const float light =
      look.light + scene_.lamp_power / (1.0f + (lx * lx + ly * ly + lz * lz) * scene_.lamp_inv_r2);
  z = t;
  id = static_cast<std::uint8_t>(((object + 1) << 3) | face);
  return albedo * light * f.gain;
}

void Renderer::trace_tile(const Frame& f, int tx, int ty, const BoxF* local, int n) {
  const int w = rays_.width;
  const int u1 = std::min(w, (tx + 1) * RayTable::kTile),
            v1 = std::min(rays_.height, (ty + 1) * RayTable::kTile);
  const float* __restrict rx = rays_.x.data();
  const float* __restrict ry = rays_.y.data();
  const float* __restrict fp = rays_.footprint.data();
  const float* __restrict vig = rays_.vignette.data();
  float* __restrict out = sharp_.data();
  float* __restrict z = depth_.data();
  std::uint8_t* __restrict id = id_.data();
  const int u0 = tx * RayTable::kTile, v0 = ty * RayTable::kTile;
  // A tile without object candidates whose border rays all leave the room through the
  // same face is a single plane: one division per pixel.
  int plane = -1;
  if (n == 0) {
    auto room_face = [&](int u, int v) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      float zz;
      std::uint8_t ii;
      shade_face(f, rx[i], ry[i], zz, ii);
      return static_cast<int>(ii & 7);
    };
    const int um = (u0 + u1 - 1) / 2, vm = (v0 + v1 - 1) / 2;
    plane = room_face(u0, v0);
    for (auto [u, v] : {std::pair{u1 - 1, v0},
                        {u0, v1 - 1},
                        {u1 - 1, v1 - 1},
                        {um, v0},
                        {um, v1 - 1},
                        {u0, vm},
                        {u1 - 1, vm}})
      if (room_face(u, v) != plane) plane = -1;
  }
  if (plane >= 0) {
    const int a = plane >> 1;
    const float dist = (plane & 1) ? f.room_hi[a] : f.room_lo[a];
    const float ca = f.c0[a], cb = f.c1[a], cc = f.c2[a];
    for (int v = v0; v < v1; ++v) {
      for (int u = u0; u < u1; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * w + u;
        const float x = rx[i], y = ry[i];
        const float d[3] = {f.c0[0] * x + f.c1[0] * y + f.c2[0],
                            f.c0[1] * x + f.c1[1] * y + f.c2[1],
                            f.c0[2] * x + f.c1[2] * y + f.c2[2]};
        const float t = dist / (ca * x + cb * y + cc);
        out[i] = surface(f, d, t, -1, plane, fp[i], z[i], id[i]) * vig[i];
      }
    }
    return;
  }
  for (int v = v0; v < v1; ++v) {
    for (int u = u0; u < u1; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      out[i] = shade(f, local, n, rx[i], ry[i], fp[i], z[i], id[i]) * vig[i];
    }
  }
}

// Room face (id & 7) hit by the ray through (x, y), ignoring objects.
void Renderer::shade_face(const Frame& f, float x, float y, float& z, std::uint8_t& id) const {
  const float d[3] = {f.c0[0] * x + f.c1[0] * y + f.c2[0], f.c0[1] * x + f.c1[1] * y + f.c2[1],
                      f.c0[2] * x + f.c1[2] * y + f.c2[2]};
  float t = 1e30f;
  int face = 0;
  for (int k = 0; k < 3; ++k) {
    const float tk = (d[k] > 0 ? f.room_hi[k] : f.room_lo[k]) / d[k];
    if (tk < t) {
      t = tk;
      face = 2 * k + (d[k] > 0 ? 1 : 0);
    }
  }
  z = t;
  id = static_cast<std::uint8_t>(face);
}

cv::Mat Renderer::render(const Eigen::Isometry3d& T_w_c, const CameraVelocity& vel,
                         const RenderSettings& s) {
  Frame f;
  const Eigen::Matrix3f R = T_w_c.linear().cast<float>();
  const Eigen::Vector3f o = T_w_c.translation().cast<float>();
  for (int k = 0; k < 3; ++k) {
    f.c0[k] = R(k, 0);
    f.c1[k] = R(k, 1);
    f.c2[k] = R(k, 2);
    f.o[k] = o[k];
    f.room_lo[k] = scene_.room.lo[k] - o[k];
    f.room_hi[k] = scene_.room.hi[k] - o[k];
    f.lamp[k] = scene_.lamp[k];
  }
  f.gain = static_cast<float>(s.gain);

  // Bounding spheres of the objects in the camera frame, for per-tile culling.
  struct Sphere {
    Eigen::Vector3f c;
    float dist, r, ang_r;
  };
  std::vector<Sphere> spheres;
  for (std::size_t b = 0; b < scene_.objects.size(); ++b) {
    const Box& box = scene_.objects[b];
    BoxF bf;
    for (int k = 0; k < 3; ++k) {
      bf.lo[k] = box.lo[k] - o[k];
      bf.hi[k] = box.hi[k] - o[k];
    }
    bf.index = static_cast<int>(b);
    f.boxes.push_back(bf);
    Sphere sp;
    sp.c = R.transpose() * (0.5f * (box.lo + box.hi) - o);
    sp.r = 0.5f * (box.hi - box.lo).norm() * 1.001f;
    sp.dist = sp.c.norm();
    sp.ang_r = sp.dist > sp.r ? std::asin(sp.r / sp.dist) : 0.f;
    spheres.push_back(sp);
  }

  // Candidate boxes of every tile, kept for the silhouette pass.
  std::vector<BoxF> tile_boxes;
  std::vector<std::pair<int, int>> tile_range(static_cast<std::size_t>(rays_.tiles_x) *
                                              rays_.tiles_y);
  std::vector<int> candidates;
  for (int ty = 0; ty < rays_.tiles_y; ++ty) {
    for (int tx = 0; tx < rays_.tiles_x; ++tx) {
      const std::size_t ti = static_cast<std::size_t>(ty) * rays_.tiles_x + tx;
      candidates.clear();
      for (std::size_t b = 0; b < spheres.size(); ++b) {
        const Sphere& sp = spheres[b];
        if (sp.dist <= sp.r) {
          candidates.push_back(static_cast<int>(b));
          continue;
        }
        const float ang = std::acos(std::clamp(rays_.tile_axis[ti].dot(sp.c) / sp.dist, -1.f, 1.f));
        if (ang - sp.ang_r <= rays_.tile_half_angle[ti] + 1e-3f)
          candidates.push_back(static_cast<int>(b));
      }
      tile_range[ti].first = static_cast<int>(tile_boxes.size());
      for (int c : candidates) tile_boxes.push_back(f.boxes[static_cast<std::size_t>(c)]);
      tile_range[ti].second = static_cast<int>(candidates.size());
      trace_tile(f, tx, ty, tile_boxes.data() + tile_range[ti].first, tile_range[ti].second);
    }
  }

  const int w = rays_.width, h = rays_.height;
  // Silhouettes: supersample pixels whose surface differs from a neighbour's (4 rays).
  if (s.antialias) {
    std::vector<std::uint8_t> edge(sharp_.size(), 0);
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * w + u;
        if (u + 1 < w && id_[i] != id_[i + 1]) edge[i] = edge[i + 1] = 1;
        if (v + 1 < h && id_[i] != id_[i + w]) edge[i] = edge[i + w] = 1;
      }
    }
    auto lerp_table = [&](const std::vector<float>& t, float uf, float vf) {
      uf = std::clamp(uf, 0.f, float(w - 1));
      vf = std::clamp(vf, 0.f, float(h - 1));
      const int u0 = std::min(static_cast<int>(uf), w - 2),
                v0 = std::min(static_cast<int>(vf), h - 2);
      const float a = uf - u0, b = vf - v0;
      const std::size_t i = static_cast<std::size_t>(v0) * w + u0;
      return (1 - b) * ((1 - a) * t[i] + a * t[i + 1]) +
             b * ((1 - a) * t[i + w] + a * t[i + w + 1]);
    };
    static const float kOff[4][2] = {
        {-0.25f, -0.25f}, {0.25f, -0.25f}, {-0.25f, 0.25f}, {0.25f, 0.25f}};
    for (int v = 0; v < h; ++v) {
      for (int u = 0; u < w; ++u) {
        const std::size_t i = static_cast<std::size_t>(v) * w + u;
        if (!edge[i]) continue;
        float sum = 0, z;
        std::uint8_t id;
        for (const auto& off : kOff) {
          const float uf = u + off[0], vf = v + off[1];
          // Sub-pixel rays stay inside the tile's cone (its half-angle has a pixel of margin).
          const auto& r = tile_range[static_cast<std::size_t>(v / RayTable::kTile) * rays_.tiles_x +
                                     u / RayTable::kTile];
          sum += shade(f, tile_boxes.data() + r.first, r.second, lerp_table(rays_.x, uf, vf),
                       lerp_table(rays_.y, uf, vf), rays_.footprint[i], z, id);
        }
        sharp_[i] = 0.25f * sum * rays_.vignette[i];
      }
    }
  }

  // Motion blur: average along each pixel's image-space velocity over the exposure.
  const std::vector<float>* src = &sharp_;
  if (s.exposure_s > 0) {
    motion_blur(vel, s.exposure_s);
    src = &blurred_;
  }

  // Noise and quantization.
  float noise_std[256];
  for (int l = 0; l < 256; ++l) {
    noise_std[l] = static_cast<float>(std::sqrt(s.noise_sigma * s.noise_sigma + s.shot_noise * l));
  }
  const bool noisy = s.noise_sigma > 0 || s.shot_noise > 0;
  const bool pattern = s.fixed_pattern != nullptr && !s.fixed_pattern->empty();
  if (pattern && (s.fixed_pattern->width != w || s.fixed_pattern->height != h))
    throw std::invalid_argument("fixed pattern size differs from the camera's");
  const float* fp_gain = pattern ? s.fixed_pattern->gain.data() : nullptr;
  const float* fp_offset = pattern ? s.fixed_pattern->offset.data() : nullptr;
  Rng rng(s.noise_seed);
  cv::Mat out(h, w, CV_8UC1);
  constexpr float kIrwinHallScale =
      1.7320508f / 65536.0f;  // sum of 4 uniform 16-bit values -> unit variance
  for (int v = 0; v < h; ++v) {
    std::uint8_t* row = out.ptr<std::uint8_t>(v);
    for (int u = 0; u < w; ++u) {
      const std::size_t i = static_cast<std::size_t>(v) * w + u;
      float val = (*src)[i];
      if (pattern) val *= fp_gain[i];
      if (noisy) {
        const std::uint64_t r = rng.next();
        const int sum = static_cast<int>(r & 0xFFFF) + static_cast<int>((r >> 16) & 0xFFFF) +
                        static_cast<int>((r >> 32) & 0xFFFF) + static_cast<int>(r >> 48);
        const int level = std::clamp(static_cast<int>(val), 0, 255);
        val += (static_cast<float>(sum) - 131070.0f) * kIrwinHallScale * noise_std[level];
      }
      if (pattern) val += fp_offset[i];
      row[u] = static_cast<std::uint8_t>(std::lround(std::clamp(val, 0.0f, 255.0f)));
    }
  }
  return out;
}

void Renderer::motion_blur(const CameraVelocity& vel, double exposure_s) {
  const int w = rays_.width, h = rays_.height;
  const Eigen::Vector3f wc = vel.omega_c.cast<float>(), vc = vel.v_c.cast<float>();
  const float T = static_cast<float>(exposure_s);
  // Image displacement over the exposure of the static point seen at each pixel.
  for (std::size_t i = 0; i < depth_.size(); ++i) {
    const float Z = depth_[i], x = rays_.x[i], y = rays_.y[i];
    const Eigen::Vector3f P(Z * x, Z * y, Z);
    const Eigen::Vector3f Pd = -wc.cross(P) - vc;
    const float xd = (Pd.x() - x * Pd.z()) / Z, yd = (Pd.y() - y * Pd.z()) / Z;
    flow_u_[i] = T * (rays_.j00[i] * xd + rays_.j01[i] * yd);
    flow_v_[i] = T * (rays_.j10[i] * xd + rays_.j11[i] * yd);
  }
  auto sample = [&](float uf, float vf) {
    uf = std::clamp(uf, 0.f, float(w - 1));
    vf = std::clamp(vf, 0.f, float(h - 1));
    const int u0 = std::min(static_cast<int>(uf), w - 2),
              v0 = std::min(static_cast<int>(vf), h - 2);
    const float a = uf - u0, b = vf - v0;
    const std::size_t i = static_cast<std::size_t>(v0) * w + u0;
    return (1 - b) * ((1 - a) * sharp_[i] + a * sharp_[i + 1]) +
           b * ((1 - a) * sharp_[i + w] + a * sharp_[i + w + 1]);
  };
  auto taps_for = [](float len) { return std::min(16, static_cast<int>(len) + 2); };
  const int K = RayTable::kTile;
  for (int ty = 0; ty < rays_.tiles_y; ++ty) {
    for (int tx = 0; tx < rays_.tiles_x; ++tx) {
      const int u0 = tx * K, v0 = ty * K, u1 = std::min(w, u0 + K), v1 = std::min(h, v0 + K);
      double mu = 0, mv = 0;
      for (int v = v0; v < v1; ++v)
        for (int u = u0; u < u1; ++u) {
          mu += flow_u_[static_cast<std::size_t>(v) * w + u];
          mv += flow_v_[static_cast<std::size_t>(v) * w + u];
        }
      const float cnt = static_cast<float>((u1 - u0) * (v1 - v0));
      const float fu = static_cast<float>(mu / cnt), fv = static_cast<float>(mv / cnt);
      float dev = 0;
      for (int v = v0; v < v1; ++v)
        for (int u = u0; u < u1; ++u) {
          const std::size_t i = static_cast<std::size_t>(v) * w + u;
          dev = std::max(dev, std::abs(flow_u_[i] - fu) + std::abs(flow_v_[i] - fv));
        }
      const float len = std::sqrt(fu * fu + fv * fv);
      const int taps = taps_for(len);
      const float su = fu / taps, sv = fv / taps;
      const float ou = -0.5f * fu + 0.5f * su, ov = -0.5f * fv + 0.5f * sv;
      const float reach_u = std::abs(fu) * 0.5f + 1.f, reach_v = std::abs(fv) * 0.5f + 1.f;
      const bool inside = u0 - reach_u >= 0 && u1 - 1 + reach_u < w - 1 && v0 - reach_v >= 0 &&
                          v1 - 1 + reach_v < h - 1;
      if (dev < 0.25f && len < 0.25f) {
        for (int v = v0; v < v1; ++v)
          for (int u = u0; u < u1; ++u)
            blurred_[static_cast<std::size_t>(v) * w + u] =
                sharp_[static_cast<std::size_t>(v) * w + u];
      } else if (dev < 0.25f && inside) {
        // One kernel for the whole tile: fixed offsets and bilinear weights per tap.
        float acc[RayTable::kTile * RayTable::kTile] = {};
        for (int k = 0; k < taps; ++k) {
          const float du = ou + k * su, dv = ov + k * sv;
          const int iu = static_cast<int>(std::floor(du)), iv = static_cast<int>(std::floor(dv));
          const float a = du - iu, b = dv - iv;
          const float w00 = (1 - a) * (1 - b), w01 = a * (1 - b), w10 = (1 - a) * b, w11 = a * b;
          for (int v = v0; v < v1; ++v) {
            const float* q = sharp_.data() + static_cast<std::ptrdiff_t>(v + iv) * w + iu;
            float* ac = acc + (v - v0) * K;
            for (int u = u0; u < u1; ++u)
              ac[u - u0] += w00 * q[u] + w01 * q[u + 1] + w10 * q[u + w] + w11 * q[u + w + 1];
          }
        }
        const float inv = 1.0f / taps;
        for (int v = v0; v < v1; ++v)
          for (int u = u0; u < u1; ++u)
            blurred_[static_cast<std::size_t>(v) * w + u] = acc[(v - v0) * K + (u - u0)] * inv;
      } else {
        for (int v = v0; v < v1; ++v) {
          for (int u = u0; u < u1; ++u) {
            const std::size_t i = static_cast<std::size_t>(v) * w + u;
            const float pfu = flow_u_[i], pfv = flow_v_[i];
            const float plen = std::sqrt(pfu * pfu + pfv * pfv);
            if (plen < 0.25f) {
              blurred_[i] = sharp_[i];
              continue;
            }
            const int n = taps_for(plen);
            const float psu = pfu / n, psv = pfv / n;
            float pu = u - 0.5f * pfu + 0.5f * psu, pv = v - 0.5f * pfv + 0.5f * psv, sum = 0;
            for (int k = 0; k < n; ++k, pu += psu, pv += psv) sum += sample(pu, pv);
            blurred_[i] = sum / n;
          }
        }
      }
    }
  }
}

}  // namespace navion::synth
