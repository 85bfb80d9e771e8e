// Native C-simulation speed of the VFE kernels at the maximum configuration
// on a rendered 752 x 480 stereo pair (navion_synth "easy"): per kernel, and
// per non-keyframe (FT: pyramid of the new frame + tracking 200 features)
// and per keyframe (FT + UR of both frames + compression of the rectified
// pair + SM of 200 features + FD detect and select + both RANSACs).
// Figures only; nothing passes or fails on time.
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "navion/fc/fc_tops.h"
#include "navion/ft/ft_tops.h"
#include "navion/golden/vfe/lk_tracker.h"
#include "navion/golden/vfe/ransac.h"
#include "navion/golden/vfe/rectify.h"
#include "navion/golden/vfe/shi_tomasi.h"
#include "navion/gv/gv_tops.h"
#include "navion/fd/fd_tops.h"
#include "navion/sm/sm_tops.h"
#include "navion/ur/ur_tops.h"
#include "navion/ur/ur_grid.h"
#include "navion/test/vfe_frames.h"

namespace gv = navion::golden::vfe;
using navion::kernels::fc::word;
using namespace navion::tops;

namespace {

struct Fixture {
  navion::test::RenderedSequence seq = navion::test::render_sequence("easy", 20, 2);
  std::vector<word> l0a = std::vector<word>(kFtWords0), l0b = std::vector<word>(kFtWords0);
  std::vector<std::uint8_t> l1a = std::vector<std::uint8_t>(kFtPixels1),
                            l1b = std::vector<std::uint8_t>(kFtPixels1);
  std::vector<std::uint8_t> l2a = std::vector<std::uint8_t>(kFtPixels2),
                            l2b = std::vector<std::uint8_t>(kFtPixels2);
  std::vector<ft_coord> px = std::vector<ft_coord>(kFtFeatures), py = px, qx = px, qy = px;
  int n = 0;
  navion::test::UrGrid gl, gr;
  std::vector<word> right_raw = std::vector<word>(kFtWords0);
  std::vector<word> lrect = std::vector<word>(kFtWords0), rrect = std::vector<word>(kFtWords0);
  std::vector<sm_coord> sx = std::vector<sm_coord>(kSmFeatures), sy = sx;
  navion::kernels::sm::params sm;
  // GV inputs.
  std::vector<gv_point> pa = std::vector<gv_point>(600), pb = pa;
  std::vector<gv_bearing> fa = std::vector<gv_bearing>(600), fb = fa;
  std::vector<gv_rot> R = std::vector<gv_rot>(9);
  std::vector<std::uint8_t> table1 = std::vector<std::uint8_t>(201), table2 = table1;

  Fixture() {
    navion_ft_pyramid_top(seq.left[0].ptr<std::uint8_t>(), l0a.data(), l1a.data(), l2a.data());
    navion_ft_pyramid_top(seq.left[1].ptr<std::uint8_t>(), l0b.data(), l1b.data(), l2b.data());
    navion_frame_compress_top(seq.right[1].ptr<std::uint8_t>(), right_raw.data());
    gv::ShiTomasiDetector det(gv::FdParams{});
    std::vector<gv::Candidate> cand;
    det.detect(seq.left[0], cand);
    const auto pts = det.select(seq.left[0], cand, {}, kFtFeatures);
    n = static_cast<int>(pts.size());
    for (int i = 0; i < n; ++i) {
      px[i] = qx[i] = ft_coord(pts[i].x);
      py[i] = qy[i] = ft_coord(pts[i].y);
    }
    const gv::StereoRectifier rect(seq.cam0, seq.cam1, gv::UrParams{});
    const auto& s = rect.rectification();
    gl = navion::test::ur_grid(seq.cam0, s.R_rl_c0, s.K_left, kUrGrid);
    gr = navion::test::ur_grid(seq.cam1, s.R_rr_c1, s.K_right, kUrGrid);
    std::vector<std::uint8_t> a(kUrRows * kUrCols), b(kUrRows * kUrCols);
    navion_ur_top(l0b.data(), gl.x.data(), gl.y.data(), a.data());
    navion_ur_top(right_raw.data(), gr.x.data(), gr.y.data(), b.data());
    navion_frame_compress_top(a.data(), lrect.data());
    navion_frame_compress_top(b.data(), rrect.data());
    for (int i = 0; i < n; ++i) {
      sx[i] = sm_coord(pts[i].x);
      sy[i] = sm_coord(pts[i].y);
    }
    sm = navion::kernels::sm::params_from(900, 2, 0.1, 15, true, s.focal(), s.baseline, 255);
    for (int i = 0; i < 200; ++i) {
      const double u = std::sin(i * 1.7), v = std::cos(i * 2.3), z = 3 + 2 * std::sin(i * 0.7);
      const double q[3] = {u, v, z}, w[3] = {u + 0.1, v - 0.02 + (i % 4 == 0 ? 0.5 : 0), z + 0.05};
      const double nq = std::sqrt(u * u + v * v + z * z),
                   nw = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
      for (int k = 0; k < 3; ++k) {
        pa[3 * i + k] = gv_point(q[k]);
        pb[3 * i + k] = gv_point(w[k]);
        fa[3 * i + k] = gv_bearing(q[k] / nq);
        fb[3 * i + k] = gv_bearing(w[k] / nw);
      }
    }
    for (int k = 0; k < 9; ++k) R[k] = gv_rot(k % 4 == 0 ? 1.0 : 0.0);
    for (int c = 0; c <= 200; ++c) {
      table1[c] = static_cast<std::uint8_t>(gv::ransac_iterations(c / 200.0, 1, 0.995, 100));
      table2[c] = static_cast<std::uint8_t>(gv::ransac_iterations(c / 200.0, 2, 0.995, 100));
    }
  }
};

Fixture& fx() {
  static Fixture f;
  return f;
}

const navion::kernels::lk::params kLk = navion::kernels::lk::params_from(30, 0.1, 1e-4, 20, 15);

void pyramid(Fixture& f) {
  navion_ft_pyramid_top(f.seq.left[1].ptr<std::uint8_t>(), f.l0b.data(), f.l1b.data(),
                        f.l2b.data());
}

void track(Fixture& f) {
  std::vector<ft_coord> x = f.qx, y = f.qy;
  std::vector<std::uint8_t> st(kFtFeatures);
  navion_ft_track_top(f.l0a.data(), f.l1a.data(), f.l2a.data(), f.l0b.data(), f.l1b.data(),
                      f.l2b.data(), f.px.data(), f.py.data(), x.data(), y.data(), st.data(), f.n,
                      kLk.max_iterations, kLk.eps2, kLk.min_eig2, kLk.max_sad);
  benchmark::DoNotOptimize(x.data());
}

void rectify_pair(Fixture& f) {
  std::vector<std::uint8_t> a(kUrRows * kUrCols), b(kUrRows * kUrCols);
  navion_ur_top(f.l0b.data(), f.gl.x.data(), f.gl.y.data(), a.data());
  navion_ur_top(f.right_raw.data(), f.gr.x.data(), f.gr.y.data(), b.data());
  navion_frame_compress_top(a.data(), f.lrect.data());
  navion_frame_compress_top(b.data(), f.rrect.data());
}

void match(Fixture& f) {
  std::vector<sm_disp> d(kSmFeatures);
  std::vector<std::uint8_t> row(kSmFeatures), st(kSmFeatures);
  navion_sm_top(f.lrect.data(), f.rrect.data(), f.sx.data(), f.sy.data(), d.data(), row.data(),
                st.data(), f.n, f.sm.max_ssd, f.sm.min_contrast, f.sm.min_disp, f.sm.max_disp,
                f.sm.subpixel);
  benchmark::DoNotOptimize(d.data());
}

void detect_select(Fixture& f) {
  std::vector<fd_score> cs(kFdCandidates);
  std::vector<std::uint16_t> cx(kFdCandidates), cy(kFdCandidates), ox(kFdFeatures), oy(kFdFeatures);
  std::vector<std::uint8_t> cc(35);
  navion_fd_detect_top(f.seq.left[1].ptr<std::uint8_t>(), cx.data(), cy.data(), cs.data(),
                       cc.data(), 8, 1049, 19);
  std::vector<fd_coord> ex(kFdFeatures), ey(kFdFeatures);
  for (int i = 0; i < 120; ++i) {
    ex[i] = fd_coord(f.qx[i].to_double());
    ey[i] = fd_coord(f.qy[i].to_double());
  }
  benchmark::DoNotOptimize(navion_fd_select_top(cx.data(), cy.data(), cc.data(), ex.data(),
                                                ey.data(), 120, 80, ox.data(), oy.data(),
                                                100 * 65536));
}

void ransac(Fixture& f) {
  std::vector<std::uint8_t> in(200);
  std::int32_t t[3], r[3];
  navion_gv_stereo_top(f.pa.data(), f.pb.data(), f.R.data(), 200, 100, 5, 65536, 12345,
                       f.table1.data(), in.data(), t, r);
  navion_gv_mono_top(f.fa.data(), f.fb.data(), f.R.data(), 200, 100, 10, 8418, 12345,
                     f.table2.data(), in.data(), t, r);
  benchmark::DoNotOptimize(t);
}

template <void (*F)(Fixture&)>
void run(benchmark::State& state) {
  Fixture& f = fx();
  for (auto _ : state) F(f);
  state.counters["calls/s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}

void non_keyframe(Fixture& f) {
  pyramid(f);
  track(f);
}

void keyframe(Fixture& f) {
  non_keyframe(f);
  rectify_pair(f);
  match(f);
  detect_select(f);
  ransac(f);
}

}  // namespace

BENCHMARK(run<pyramid>)->Name("ft_pyramid_752x480")->Unit(benchmark::kMillisecond);
BENCHMARK(run<track>)->Name("ft_track_200_features")->Unit(benchmark::kMillisecond);
BENCHMARK(run<rectify_pair>)->Name("ur_stereo_pair_and_compression")->Unit(benchmark::kMillisecond);
BENCHMARK(run<match>)->Name("sm_200_features")->Unit(benchmark::kMillisecond);
BENCHMARK(run<detect_select>)->Name("fd_detect_and_select")->Unit(benchmark::kMillisecond);
BENCHMARK(run<ransac>)->Name("gv_stereo_and_mono_200")->Unit(benchmark::kMillisecond);
BENCHMARK(run<non_keyframe>)->Name("vfe_non_keyframe")->Unit(benchmark::kMillisecond);
BENCHMARK(run<keyframe>)->Name("vfe_keyframe")->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
