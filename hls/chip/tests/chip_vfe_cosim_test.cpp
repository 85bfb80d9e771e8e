// The chip's vision front end in RTL (rtl_gen's Verilog of
// navion_chip_vfe_top, every block a sub-module on the top's memories,
// Verilated) against the same top compiled natively: configured from the
// register resets (stereo, keyframe interval 0.2 s) with a lens-like UR grid,
// then a synthetic stereo sequence at 20 Hz (a smooth random texture moving
// 1.25 px right and 0.5 px up per frame, the right frame 24 px apart):
// frame 0 is a keyframe (FD, UR, FC, SM and both RANSACs run), frames 1-3
// only track (FT), frame 4 is the interval's keyframe (mono and stereo
// RANSAC on the tracks of frame 0). Every field of every frame's report and
// the whole tracking memory are compared word for word (doubles by bit
// pattern). Prints the cycles of each call and the model's speed.
// NAVION_CHIP_VFE_FRAMES sets the number of frames (default 5).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "chip_vfe_rtl.h"
#include "navion/chip/chip_regmap.h"
#include "navion/chip/chip_vfe_top.h"

namespace {

namespace kc = navion::kernels::chip;
namespace ur = navion::kernels::ur;
using navion::tops::kUrNodes;

constexpr int kCell = 8;  // texture cells, px
constexpr int kTexCols = kc::kCols / kCell + 40, kTexRows = kc::kRows / kCell + 40;

// A smooth random scene: bilinear between random values on an 8-px lattice.
struct Scene {
  std::vector<double> v;
  explicit Scene(unsigned seed) : v(size_t(kTexCols) * kTexRows) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> d(20.0, 235.0);
    for (double& x : v) x = d(rng);
  }
  std::uint8_t at(double x, double y) const {
    const double gx = x / kCell + 8, gy = y / kCell + 8;
    const int ix = int(std::floor(gx)), iy = int(std::floor(gy));
    const double fx = gx - ix, fy = gy - iy;
    auto g = [&](int c, int r) { return v[size_t(r) * kTexCols + size_t(c)]; };
    const double s = (1 - fy) * ((1 - fx) * g(ix, iy) + fx * g(ix + 1, iy)) +
                     fy * ((1 - fx) * g(ix, iy + 1) + fx * g(ix + 1, iy + 1));
    return static_cast<std::uint8_t>(std::lround(s));
  }
};

std::vector<std::uint8_t> frame(const Scene& s, double dx, double dy) {
  std::vector<std::uint8_t> f(kc::kPixels);
  for (int r = 0; r < kc::kRows; ++r)
    for (int c = 0; c < kc::kCols; ++c) f[size_t(r) * kc::kCols + size_t(c)] = s.at(c + dx, r + dy);
  return f;
}

// UR's grids: a mild barrel-like remap about the centre, both cameras.
std::vector<ur::node> maps() {
  std::vector<ur::node> m(4 * kUrNodes);
  const int nc = kc::kCols / kCell + 1;
  for (int k = 0; k < kUrNodes; ++k) {
    const double x = (k % nc) * kCell, y = (k / nc) * kCell;
    const double u = (x - 376) / 376, v = (y - 240) / 376, r2 = u * u + v * v;
    const double s = 1 - 0.02 * r2;
    m[size_t(k)] = ur::to_node(376 + (x - 376) * s + 0.4);
    m[size_t(kUrNodes + k)] = ur::to_node(240 + (y - 240) * s - 0.3);
    m[size_t(2 * kUrNodes + k)] = ur::to_node(376 + (x - 376) * s - 0.6);
    m[size_t(3 * kUrNodes + k)] = ur::to_node(240 + (y - 240) * s + 0.2);
  }
  return m;
}

template <class T>
bool same_bits(const T& a, const T& b) {
  return std::memcmp(&a, &b, sizeof(T)) == 0;
}

// The first differing element of two arrays of n, or "" when they agree.
template <class T>
std::string diff(const char* name, const T* a, const T* b, int n) {
  for (int i = 0; i < n; ++i)
    if (!same_bits(a[i], b[i])) {
      std::ostringstream os;
      os << name << "[" << i << "] differs";
      if constexpr (std::is_arithmetic_v<T>) os << ": rtl " << +a[i] << ", csim " << +b[i];
      return os.str();
    }
  return {};
}

std::vector<std::string> compare(const kc::vfe_frame_out& r, const kc::vfe_frame_out& c) {
  std::vector<std::string> d;
  auto scalar = [&](const char* n, auto x, auto y) {
    if (!same_bits(x, y)) {
      std::ostringstream os;
      os << n << ": rtl " << +x << ", csim " << +y;
      d.push_back(os.str());
    }
  };
  scalar("keyframe", r.keyframe, c.keyframe);
  scalar("predetected", r.predetected, c.predetected);
  scalar("status", r.status, c.status);
  scalar("tracked", r.tracked, c.tracked);
  scalar("lost", r.lost, c.lost);
  scalar("mono_removed", r.mono_removed, c.mono_removed);
  scalar("stereo_removed", r.stereo_removed, c.stereo_removed);
  scalar("aged_out", r.aged_out, c.aged_out);
  scalar("detected", r.detected, c.detected);
  scalar("detect_ok", r.detect_ok, c.detect_ok);
  for (const auto& [n, a, b] :
       {std::tuple{"mono", &r.mono, &c.mono}, std::tuple{"stereo", &r.stereo, &c.stereo}}) {
    const std::string s(n);
    scalar((s + ".status").c_str(), a->status, b->status);
    scalar((s + ".inliers").c_str(), a->inliers, b->inliers);
    scalar((s + ".iterations").c_str(), a->iterations, b->iterations);
    for (int k = 0; k < 3; ++k) scalar((s + ".t").c_str(), a->t[k], b->t[k]);
  }
  for (const std::string& s :
       {diff("R_ckf_c", r.R_ckf_c, c.R_ckf_c, 9), diff("xn", r.xn, c.xn, 2 * kc::kTracks)})
    if (!s.empty()) d.push_back(s);
  return d;
}

std::vector<std::string> compare(const kc::track_memory& r, const kc::track_memory& c) {
  std::vector<std::string> d;
  const int n = kc::kTracks;
  for (const std::string& s :
       {diff("id", r.id, c.id, n), diff("x", r.x, c.x, n), diff("y", r.y, c.y, n),
        diff("age", r.age, c.age, n), diff("f_kf", r.f_kf, c.f_kf, 3 * n),
        diff("has_p_kf", r.has_p_kf, c.has_p_kf, n), diff("p_kf", r.p_kf, c.p_kf, 3 * n),
        diff("st_status", r.st_status, c.st_status, n),
        diff("st_left", r.st_left, c.st_left, 2 * n),
        diff("st_right", r.st_right, c.st_right, 2 * n),
        diff("st_disparity", r.st_disparity, c.st_disparity, n),
        diff("st_depth", r.st_depth, c.st_depth, n), diff("st_p", r.st_p, c.st_p, 3 * n),
        diff("count", &r.count, &c.count, 1)})
    if (!s.empty()) d.push_back(s);
  return d;
}

TEST(ChipVfeCosim, FramesMatchTheCsimWordForWord) {
  int frames = 5;
  if (const char* e = std::getenv("NAVION_CHIP_VFE_FRAMES")) frames = std::atoi(e);
  ASSERT_GE(frames, 1) << "NAVION_CHIP_VFE_FRAMES";
  const std::vector<ur::node> grid = maps();
  const auto regs = navion::chip::kRegReset;
  const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};

  navion_chip_vfe_top(kc::kVfeOpConfigure, regs.data(), grid.data(), 0, nullptr, nullptr, nullptr,
                      nullptr, nullptr);
  auto t0 = std::chrono::steady_clock::now();
  rtl::navion_chip_vfe_top(kc::kVfeOpConfigure, regs.data(), grid.data(), 0, nullptr, nullptr,
                           nullptr, nullptr, nullptr);
  std::chrono::duration<double> wall = std::chrono::steady_clock::now() - t0;
  // navion_chip_vfe_top_cycles(): the cycles of the latest call.
  std::printf("chip_vfe configure: %llu cycles, %.1f s\n",
              static_cast<unsigned long long>(rtl::navion_chip_vfe_top_cycles()), wall.count());

  const Scene scene(11);
  auto out_c = std::make_unique<kc::vfe_frame_out>(), out_r = std::make_unique<kc::vfe_frame_out>();
  auto tr_c = std::make_unique<kc::track_memory>(), tr_r = std::make_unique<kc::track_memory>();
  int keyframes = 0, tracked = 0;
  for (int f = 0; f < frames; ++f) {
    const std::int64_t t_ns = 1'000'000'000LL + f * 50'000'000LL;
    const std::vector<std::uint8_t> left = frame(scene, 1.25 * f, -0.5 * f);
    const std::vector<std::uint8_t> right = frame(scene, 1.25 * f + 24.0, -0.5 * f);
    std::memset(out_c.get(), 0, sizeof(kc::vfe_frame_out));
    std::memset(out_r.get(), 0, sizeof(kc::vfe_frame_out));
    std::memset(tr_c.get(), 0, sizeof(kc::track_memory));
    std::memset(tr_r.get(), 0, sizeof(kc::track_memory));
    navion_chip_vfe_top(kc::kVfeOpFrame, nullptr, nullptr, t_ns, left.data(), right.data(), I,
                        out_c.get(), tr_c.get());
    t0 = std::chrono::steady_clock::now();
    rtl::navion_chip_vfe_top(kc::kVfeOpFrame, nullptr, nullptr, t_ns, left.data(), right.data(), I,
                             out_r.get(), tr_r.get());
    wall = std::chrono::steady_clock::now() - t0;
    const std::uint64_t cycles = rtl::navion_chip_vfe_top_cycles();
    std::printf(
        "chip_vfe frame %d (%s): %llu cycles, %.1f s (%.0f cycles/s); %d tracks, tracked %d, "
        "detected %d, mono %d/%d, stereo %d/%d\n",
        f, out_c->keyframe ? "keyframe" : "tracking", static_cast<unsigned long long>(cycles),
        wall.count(), double(cycles) / wall.count(), tr_c->count, out_c->tracked, out_c->detected,
        out_c->mono.status, out_c->mono.inliers, out_c->stereo.status, out_c->stereo.inliers);
    std::fflush(stdout);  // minutes per frame: each figure as it comes
    keyframes += out_c->keyframe;
    tracked += out_c->tracked;
    for (const std::string& d : compare(*out_r, *out_c))
      ADD_FAILURE() << "frame " << f << ": " << d;
    for (const std::string& d : compare(*tr_r, *tr_c))
      ADD_FAILURE() << "frame " << f << ": tracks." << d;
  }
  // The sequence exercises what it claims: a first keyframe with features,
  // tracking on the frames after it.
  EXPECT_GE(keyframes, 1);
  if (frames > 1) EXPECT_GT(tracked, 0) << "no feature tracked from frame 0 on";
}

}  // namespace
