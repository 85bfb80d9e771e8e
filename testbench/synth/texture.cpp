#include "navion/synth/texture.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "navion/synth/random.h"

namespace navion::synth {
namespace {

// Periodic value noise on a lattice of `cells` x `cells`, smooth (cubic fade), in [0, 1].
class SmoothNoise {
 public:
  SmoothNoise(std::uint64_t seed, int cells)
      : cells_(cells), v_(static_cast<std::size_t>(cells * cells)) {
    Rng rng(seed);
    for (double& x : v_) x = rng.uniform();
  }
  double at(double u, double v) const {  // u, v in [0, 1) over one period
    const double x = u * cells_, y = v * cells_;
    const int x0 = static_cast<int>(std::floor(x)), y0 = static_cast<int>(std::floor(y));
    const double fx = fade(x - x0), fy = fade(y - y0);
    auto g = [&](int i, int j) {
      i = ((i % cells_) + cells_) % cells_;
      j = ((j % cells_) + cells_) % cells_;
      const auto n = static_cast<std::size_t>(cells_);
      return v_[static_cast<std::size_t>(j) * n + static_cast<std::size_t>(i)];
    };
    const double a = g(x0, y0) + fx * (g(x0 + 1, y0) - g(x0, y0));
    const double b = g(x0, y0 + 1) + fx * (g(x0 + 1, y0 + 1) - g(x0, y0 + 1));
    return a + fy * (b - a);
  }

 private:
  static double fade(double t) { return t * t * (3.0 - 2.0 * t); }
  int cells_;
  std::vector<double> v_;
};

struct Octave {
  int log2_w, log2_h;  // cell size (powers of two keep the texture periodic)
  int off_x, off_y;    // grid offset
  double weight;
  bool fine;  // subject to the detail mask
  std::uint64_t salt;
};

double cell_value(const Octave& o, int x, int y, int size_mask) {
  const std::uint32_t cx = static_cast<std::uint32_t>((x + o.off_x) & size_mask) >> o.log2_w;
  const std::uint32_t cy = static_cast<std::uint32_t>((y + o.off_y) & size_mask) >> o.log2_h;
  const std::uint64_t h = mix64(o.salt ^ (std::uint64_t(cx) << 32) ^ cy);
  return static_cast<double>(h >> 11) * 0x1.0p-53 * 2.0 - 1.0;
}

// Anti-aliased disc drawn into a periodic image (coverage from the distance to the rim).
void draw_disc(std::vector<float>& img, int size, double cx, double cy, double r, float value,
               float alpha) {
  const int x0 = static_cast<int>(std::floor(cx - r - 1)),
            x1 = static_cast<int>(std::ceil(cx + r + 1));
  const int y0 = static_cast<int>(std::floor(cy - r - 1)),
            y1 = static_cast<int>(std::ceil(cy + r + 1));
  const int mask = size - 1;
  for (int y = y0; y <= y1; ++y) {
    for (int x = x0; x <= x1; ++x) {
      const double d = std::hypot(x + 0.5 - cx, y + 0.5 - cy);
      const double cov = std::clamp(r - d + 0.5, 0.0, 1.0);
      if (cov <= 0) continue;
      float& p = img[static_cast<std::size_t>(y & mask) * static_cast<std::size_t>(size) +
                     static_cast<std::size_t>(x & mask)];
      p += static_cast<float>(cov) * alpha * (value - p);
    }
  }
}

void blur121_wrap(std::vector<float>& img, int size) {
  std::vector<float> tmp(img.size());
  const int m = size - 1;
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      const std::size_t r = static_cast<std::size_t>(y) * size;
      tmp[r + x] =
          0.25f * img[r + ((x - 1) & m)] + 0.5f * img[r + x] + 0.25f * img[r + ((x + 1) & m)];
    }
  for (int y = 0; y < size; ++y)
    for (int x = 0; x < size; ++x) {
      img[static_cast<std::size_t>(y) * size + x] =
          0.25f * tmp[static_cast<std::size_t>((y - 1) & m) * size + x] +
          0.5f * tmp[static_cast<std::size_t>(y) * size + x] +
          0.25f * tmp[static_cast<std::size_t>((y + 1) & m) * size + x];
    }
}

}  // namespace

Texture Texture::generate(std::uint64_t seed, TextureKind kind, double detail, int size) {
  if (size < 16 || (size & (size - 1)) != 0)
    throw std::invalid_argument("texture size must be a power of two >= 16");
  int log2_size = 0;
  while ((1 << log2_size) < size) ++log2_size;
  Rng rng(seed);
  const int mask = size - 1;
  if (kind == TextureKind::kPlain || kind == TextureKind::kBrick) {
    SmoothNoise shading(rng.next(), 4);
    const std::uint64_t salt = rng.next();
    const double inv = 1.0 / size;
    std::vector<float> img(static_cast<std::size_t>(size) * size);
    for (int y = 0; y < size; ++y) {
      for (int x = 0; x < size; ++x) {
        const double shade = shading.at(x * inv, y * inv) - 0.5;
        double v;
        if (kind == TextureKind::kPlain) {
          v = 150.0 + 16.0 * shade;  // +-8 grey levels over a quarter of the period
        } else {
          const int row = y >> 3, xs = x + ((row & 1) ? 8 : 0);
          const bool mortar = (y & 7) < 2 || (xs & 15) < 2;
          const std::uint64_t brick = mix64(salt ^ (std::uint64_t(row) << 32) ^
                                            static_cast<std::uint64_t>((xs & mask) >> 4));
          const double jitter = static_cast<double>(brick >> 11) * 0x1.0p-53 - 0.5;  // +-0.5
          v = mortar ? 70.0 + 6.0 * shade : 165.0 + 8.0 * jitter + 10.0 * shade;
        }
        img[static_cast<std::size_t>(y) * size + x] = static_cast<float>(v);
      }
    }
    if (kind == TextureKind::kBrick) blur121_wrap(img, size);
    std::vector<std::uint8_t> l0(img.size());
    for (std::size_t i = 0; i < img.size(); ++i)
      l0[i] = static_cast<std::uint8_t>(std::clamp(std::lround(img[i]), 0L, 255L));
    return from_level0(std::move(l0), size, log2_size);
  }

  // Octaves of random-valued rectangles ("Mondrian" cells) from 1/4 of the period down
  // to 4 texels: corners at every scale.
  std::vector<Octave> octaves;
  const int finest = kind == TextureKind::kObject ? 1 : 2;
  const double decay = kind == TextureKind::kFloor ? 0.8 : 0.85;
  double w = 1.0;
  for (int l = log2_size - 2; l >= finest; --l) {
    Octave o;
    const int aspect = rng.uniform_int(-1, 1);
    o.log2_w = std::clamp(l + (aspect > 0 ? 1 : 0), finest, log2_size);
    o.log2_h = std::clamp(l - (aspect < 0 ? 1 : 0), finest, log2_size);
    o.off_x = rng.uniform_int(0, mask);
    o.off_y = rng.uniform_int(0, mask);
    o.weight = w;
    o.fine = l <= log2_size - 5;
    o.salt = rng.next();
    octaves.push_back(o);
    w *= decay;
  }
  if (kind == TextureKind::kFloor) {
    // Floor tiles: a strong coarse checker of 1/8 of the period.
    Octave tiles{log2_size - 3, log2_size - 3, 0, 0, 1.6, false, rng.next()};
    octaves.insert(octaves.begin(), tiles);
  }

  SmoothNoise detail_mask(rng.next(), 6);
  SmoothNoise shading(rng.next(), 4);
  std::vector<float> img(static_cast<std::size_t>(size) * size);
  const double inv = 1.0 / size;
  for (int y = 0; y < size; ++y) {
    for (int x = 0; x < size; ++x) {
      const double m =
          detail >= 1.0
              ? 1.0
              : std::clamp((detail_mask.at(x * inv, y * inv) - (1.0 - detail)) * 6.0 + 0.5, 0.0,
                           1.0);
      double v = 0;
      for (const Octave& o : octaves)
        v += (o.fine ? m : 1.0) * o.weight * cell_value(o, x, y, mask);
      v += 1.5 * (shading.at(x * inv, y * inv) - 0.5);
      img[static_cast<std::size_t>(y) * size + x] = static_cast<float>(v);
    }
  }
  // Blobs: round edges and isolated spots at several radii.
  const int blobs = static_cast<int>((kind == TextureKind::kObject ? 500 : 250) * (size / 2048.0) *
                                     (size / 2048.0) * (0.3 + 0.7 * detail));
  for (int b = 0; b < blobs; ++b) {
    const double r = std::exp(rng.uniform(std::log(2.5), std::log(size / 24.0)));
    const double cx = rng.uniform(0, size), cy = rng.uniform(0, size);
    const float value = static_cast<float>(rng.uniform(-2.5, 2.5));
    draw_disc(img, size, cx, cy, r, value, 0.9f);
  }
  blur121_wrap(img, size);

  // Contrast stretch between the 1st and 99th percentiles into [16, 240].
  std::vector<float> sorted(img.begin(), img.end());
  const std::size_t lo_i = sorted.size() / 100, hi_i = sorted.size() - 1 - sorted.size() / 100;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(lo_i),
                   sorted.end());
  const float lo = sorted[lo_i];
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(hi_i),
                   sorted.end());
  const float hi = sorted[hi_i];
  const float scale = hi > lo ? 224.0f / (hi - lo) : 1.0f;

  std::vector<std::uint8_t> l0(img.size());
  for (std::size_t i = 0; i < img.size(); ++i) {
    l0[i] =
        static_cast<std::uint8_t>(std::clamp(std::lround(16.0f + (img[i] - lo) * scale), 0L, 255L));
  }
  return from_level0(std::move(l0), size, log2_size);
}

Texture Texture::from_level0(std::vector<std::uint8_t> l0, int size, int log2_size) {
  Texture t;
  t.size_ = size;
  t.log2_size_ = log2_size;
  // Mip levels: 2x2 box filter (periodic because the size is a power of two).
  std::vector<std::vector<std::uint8_t>> dense{std::move(l0)};
  for (int s = size / 2; s >= 4; s /= 2) {
    const std::vector<std::uint8_t>& prev = dense.back();
    std::vector<std::uint8_t> next(static_cast<std::size_t>(s) * s);
    const int ps = s * 2;
    for (int y = 0; y < s; ++y)
      for (int x = 0; x < s; ++x) {
        const int sum = prev[static_cast<std::size_t>(2 * y) * ps + 2 * x] +
                        prev[static_cast<std::size_t>(2 * y) * ps + 2 * x + 1] +
                        prev[static_cast<std::size_t>(2 * y + 1) * ps + 2 * x] +
                        prev[static_cast<std::size_t>(2 * y + 1) * ps + 2 * x + 1];
        next[static_cast<std::size_t>(y) * s + x] = static_cast<std::uint8_t>((sum + 2) / 4);
      }
    dense.push_back(std::move(next));
  }
  // Stored with a wrapped extra row and column so that bilinear lookups need no wrap.
  for (std::size_t l = 0; l < dense.size(); ++l) {
    const int s = size >> l, m = s - 1;
    std::vector<std::uint8_t> padded(static_cast<std::size_t>(s + 1) * (s + 1));
    for (int y = 0; y <= s; ++y)
      for (int x = 0; x <= s; ++x)
        padded[static_cast<std::size_t>(y) * (s + 1) + x] =
            dense[l][static_cast<std::size_t>(y & m) * s + (x & m)];
    t.levels_.push_back(std::move(padded));
    t.scale_.push_back(1.0f / static_cast<float>(1 << l));
  }
  return t;
}

}  // namespace navion::synth
