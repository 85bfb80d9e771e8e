// Procedural, tileable grey textures with corners at many scales, mipmapped.
#pragma once

#include <cstdint>
#include <vector>

namespace navion::synth {

// kPlain: paint with a faint smooth shading and no corners (a low-texture surface);
// kBrick: a periodic pattern of 16 x 8 texel bricks in half-offset rows with 2-texel
// mortar (a repeated texture: the same patch every brick).
enum class TextureKind { kWall, kFloor, kObject, kPlain, kBrick };

class Texture {
 public:
  // size must be a power of two. detail in [0, 1]: share of the surface with fine structure.
  static Texture generate(std::uint64_t seed, TextureKind kind, double detail, int size);

  int size() const { return size_; }
  int levels() const { return static_cast<int>(levels_.size()); }

  // Trilinear lookup at texel coordinates (u, v) of level 0 (wrapping), at level of detail lod.
  float sample(float u, float v, float lod) const {
    if (lod <= 0.f) return bilinear(0, u, v);
    const float max_lod = static_cast<float>(levels_.size() - 1);
    if (lod >= max_lod) return bilinear(levels() - 1, u, v);
    const int l = static_cast<int>(lod);
    const float f = lod - static_cast<float>(l);
    const float a = bilinear(l, u, v);
    const float b = bilinear(l + 1, u, v);
    return a + f * (b - a);
  }

  float bilinear(int l, float u, float v) const {
    const float s = scale_[static_cast<std::size_t>(l)];
    const float x = u * s - 0.5f;
    const float y = v * s - 0.5f;
    const float fx0 = floor_f(x);
    const float fy0 = floor_f(y);
    const float fx = x - fx0;
    const float fy = y - fy0;
    const int mask = (size_ >> l) - 1;
    const int stride = (size_ >> l) + 1;  // one wrapped column and row of padding
    const int x0 = static_cast<int>(fx0) & mask;
    const int y0 = static_cast<int>(fy0) & mask;
    const std::uint8_t* t = levels_[static_cast<std::size_t>(l)].data() + y0 * stride + x0;
    const float a = t[0];
    const float b = t[1];
    const float c = t[stride];
    const float d = t[stride + 1];
    const float top = a + fx * (b - a);
    const float bot = c + fx * (d - c);
    return top + fy * (bot - top);
  }

  // Texel (x, y) of level l, 0 <= x, y < size >> l.
  std::uint8_t texel(int l, int x, int y) const {
    const auto row = static_cast<std::size_t>(size_ >> l) + 1;  // texels per row of level l
    return levels_[static_cast<std::size_t>(l)]
                  [static_cast<std::size_t>(y) * row + static_cast<std::size_t>(x)];
  }

 private:
  // Mip levels and padding of a level-0 image of size x size texels.
  static Texture from_level0(std::vector<std::uint8_t> l0, int size, int log2_size);
  static float floor_f(float x) {
    const float t = static_cast<float>(static_cast<int>(x));
    return t > x ? t - 1.0f : t;
  }

  int size_ = 0;
  int log2_size_ = 0;
  std::vector<std::vector<std::uint8_t>> levels_;  // (n + 1) x (n + 1), last row/column wrapped
  std::vector<float> scale_;                       // 2^-level
};

}  // namespace navion::synth
