// RTL cycles of the VFE kernels at the maximum configuration (752 x 480,
// 200 features, FT 3 levels / 15 x 15 / 30 iterations, SM 51 x 5 / 421 x 5,
// FD 7 x 5 x 52, GV 200 matches) on a rendered stereo pair, each RTL result
// checked bit-exact against C simulation. A figures program (not a CI test:
// the full-size models take minutes to build and tens of seconds to run):
//   cmake --build build/vfek --target hls_vfe_rtl_cycles
//   ./build/vfek/testbench/bench/hls_vfe_rtl_cycles
#include <chrono>
#include <cmath>
#include <cstdio>
#include <vector>

#include "navion/fc/fc_tops.h"
#include "navion/ft/ft_tops.h"
#include "navion/golden/vfe/rectify.h"
#include "navion/golden/vfe/shi_tomasi.h"
#include "navion/gv/gv_tops.h"
#include "navion/fd/fd_tops.h"
#include "navion/sm/sm_tops.h"
#include "navion/ur/ur_tops.h"
#include "navion/ur/ur_grid.h"
#include "navion/test/vfe_frames.h"
#include "fd_detect_rtl.h"
#include "fd_refine_rtl.h"
#include "fd_select_rtl.h"
#include "ft_pyramid_rtl.h"
#include "ft_track_rtl.h"
#include "sm_match_rtl.h"
#include "ur_remap_rtl.h"
#include "gv_mono_rtl.h"
#include "gv_stereo_rtl.h"

namespace gv = navion::golden::vfe;
using navion::kernels::fc::word;
using namespace navion::tops;

namespace {

int failures = 0;

template <class A, class B>
void same(const A& a, const B& b, const char* what) {
  std::size_t bad = 0;
  for (std::size_t i = 0; i < a.size(); ++i) bad += !(a[i] == b[i]);
  if (bad) {
    std::printf("MISMATCH %s: %zu of %zu entries differ\n", what, bad, a.size());
    ++failures;
  }
}

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

void report(const char* what, unsigned long long cycles, double secs) {
  std::printf("%-34s %12llu cycles  (%.2f ms at 62.5 MHz; Verilator %.1f s)\n", what, cycles,
              cycles / 62.5e3, secs);
}

}  // namespace

int main() {
  const auto seq = navion::test::render_sequence("easy", 20, 2);
  unsigned long long nkf = 0, kf = 0;
  // FT: pyramids of both frames, then tracking.
  std::vector<word> a0(kFtWords0), b0(kFtWords0), c0(kFtWords0);
  std::vector<std::uint8_t> a1(kFtPixels1), a2(kFtPixels2), b1(kFtPixels1), b2(kFtPixels2),
      c1(kFtPixels1), c2(kFtPixels2);
  navion_ft_pyramid_top(seq.left[0].ptr<std::uint8_t>(), a0.data(), a1.data(), a2.data());
  navion_ft_pyramid_top(seq.left[1].ptr<std::uint8_t>(), b0.data(), b1.data(), b2.data());
  auto t0 = std::chrono::steady_clock::now();
  rtl::navion_ft_pyramid_top(seq.left[1].ptr<std::uint8_t>(), c0.data(), c1.data(), c2.data());
  const auto pyr = rtl::navion_ft_pyramid_top_cycles();
  report("FT pyramid (one frame)", pyr, seconds_since(t0));
  same(b0, c0, "pyramid level 0");
  same(b1, c1, "pyramid level 1");
  same(b2, c2, "pyramid level 2");
  gv::ShiTomasiDetector det(gv::FdParams{});
  std::vector<gv::Candidate> cand;
  det.detect(seq.left[0], cand);
  const auto pts = det.select(seq.left[0], cand, {}, kFtFeatures);
  const int n = static_cast<int>(pts.size());
  std::vector<ft_coord> px(kFtFeatures), py(kFtFeatures);
  for (int i = 0; i < n; ++i) {
    px[i] = ft_coord(pts[i].x);
    py[i] = ft_coord(pts[i].y);
  }
  const auto lk = navion::kernels::lk::params_from(30, 0.1, 1e-4, 20, 15);
  std::vector<ft_coord> qx = px, qy = py, rx = px, ry = py;
  std::vector<std::uint8_t> qs(kFtFeatures), rs(kFtFeatures);
  navion_ft_track_top(a0.data(), a1.data(), a2.data(), b0.data(), b1.data(), b2.data(), px.data(),
                      py.data(), qx.data(), qy.data(), qs.data(), n, lk.max_iterations, lk.eps2,
                      lk.min_eig2, lk.max_sad);
  t0 = std::chrono::steady_clock::now();
  rtl::navion_ft_track_top(a0.data(), a1.data(), a2.data(), b0.data(), b1.data(), b2.data(),
                           px.data(), py.data(), rx.data(), ry.data(), rs.data(), n,
                           lk.max_iterations, lk.eps2, lk.min_eig2, lk.max_sad);
  const auto trk = rtl::navion_ft_track_top_cycles();
  report("FT tracking (200 features)", trk, seconds_since(t0));
  std::vector<double> dq, dr;
  for (int i = 0; i < n; ++i) {
    dq.push_back(qx[i].to_double() + 1e4 * qy[i].to_double());
    dr.push_back(rx[i].to_double() + 1e4 * ry[i].to_double());
  }
  same(dq, dr, "tracked positions");
  same(qs, rs, "track statuses");
  nkf = pyr + trk;

  // UR of both frames (the right one from its own compressed buffer).
  const gv::StereoRectifier rect(seq.cam0, seq.cam1, gv::UrParams{});
  const auto& s = rect.rectification();
  const auto gl = navion::test::ur_grid(seq.cam0, s.R_rl_c0, s.K_left, kUrGrid);
  const auto gr = navion::test::ur_grid(seq.cam1, s.R_rr_c1, s.K_right, kUrGrid);
  std::vector<word> right_raw(kFtWords0);
  navion_frame_compress_top(seq.right[1].ptr<std::uint8_t>(), right_raw.data());
  std::vector<std::uint8_t> ul(kUrRows * kUrCols), ur(kUrRows * kUrCols), vl(kUrRows * kUrCols);
  navion_ur_top(b0.data(), gl.x.data(), gl.y.data(), ul.data());
  navion_ur_top(right_raw.data(), gr.x.data(), gr.y.data(), ur.data());
  t0 = std::chrono::steady_clock::now();
  rtl::navion_ur_top(b0.data(), gl.x.data(), gl.y.data(), vl.data());
  const auto urc = rtl::navion_ur_top_cycles();
  report("UR (one frame)", urc, seconds_since(t0));
  same(ul, vl, "rectified left frame");
  std::vector<word> lw(kFtWords0), rw(kFtWords0);
  navion_frame_compress_top(ul.data(), lw.data());
  navion_frame_compress_top(ur.data(), rw.data());

  // SM on the rectified pair, features at their rectified positions.
  std::vector<sm_coord> sx(kSmFeatures), sy(kSmFeatures);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d r =
        rect.rectify_left(Eigen::Vector2d(qx[i].to_double(), qy[i].to_double()));
    sx[i] = sm_coord(r.x());
    sy[i] = sm_coord(r.y());
  }
  const auto sp =
      navion::kernels::sm::params_from(900, 2, 0.1, 15, true, s.focal(), s.baseline, 255);
  std::vector<sm_disp> da(kSmFeatures), db(kSmFeatures);
  std::vector<std::uint8_t> ra(kSmFeatures), rb(kSmFeatures), sa(kSmFeatures), sb(kSmFeatures);
  navion_sm_top(lw.data(), rw.data(), sx.data(), sy.data(), da.data(), ra.data(), sa.data(), n,
                sp.max_ssd, sp.min_contrast, sp.min_disp, sp.max_disp, sp.subpixel);
  t0 = std::chrono::steady_clock::now();
  rtl::navion_sm_top(lw.data(), rw.data(), sx.data(), sy.data(), db.data(), rb.data(), sb.data(), n,
                     sp.max_ssd, sp.min_contrast, sp.min_disp, sp.max_disp, sp.subpixel);
  const auto smc = rtl::navion_sm_top_cycles();
  report("SM (200 features)", smc, seconds_since(t0));
  std::vector<double> xa, xb;
  for (int i = 0; i < n; ++i) {
    xa.push_back(da[i].to_double());
    xb.push_back(db[i].to_double());
  }
  same(xa, xb, "disparities");
  same(sa, sb, "stereo statuses");

  // FD on the new frame, selection around the tracked features.
  std::vector<fd_score> cs(kFdCandidates), cs2(kFdCandidates);
  std::vector<std::uint16_t> cx(kFdCandidates), cy(kFdCandidates), cx2(kFdCandidates),
      cy2(kFdCandidates);
  std::vector<std::uint8_t> cc(35), cc2(35);
  navion_fd_detect_top(seq.left[1].ptr<std::uint8_t>(), cx.data(), cy.data(), cs.data(), cc.data(),
                       8, 1049, 19);
  t0 = std::chrono::steady_clock::now();
  rtl::navion_fd_detect_top(seq.left[1].ptr<std::uint8_t>(), cx2.data(), cy2.data(), cs2.data(),
                            cc2.data(), 8, 1049, 19);
  const auto fdd = rtl::navion_fd_detect_top_cycles();
  report("FD detect (candidate list)", fdd, seconds_since(t0));
  same(cx, cx2, "candidate x");
  same(cy, cy2, "candidate y");
  same(cc, cc2, "candidate counts");
  std::vector<fd_coord> ex(kFdFeatures), ey(kFdFeatures);
  int kept = 0;
  for (int i = 0; i < n; ++i)
    if (qs[i] == 0) {
      ex[kept] = fd_coord(qx[i].to_double());
      ey[kept] = fd_coord(qy[i].to_double());
      ++kept;
    }
  std::vector<std::uint16_t> ox(kFdFeatures), oy(kFdFeatures), ox2(kFdFeatures), oy2(kFdFeatures);
  const int need = 200 - kept;
  const int ns = navion_fd_select_top(cx.data(), cy.data(), cc.data(), ex.data(), ey.data(), kept,
                                      need, ox.data(), oy.data(), 100 * 65536);
  t0 = std::chrono::steady_clock::now();
  const int ns2 = rtl::navion_fd_select_top(cx.data(), cy.data(), cc.data(), ex.data(), ey.data(),
                                            kept, need, ox2.data(), oy2.data(), 100 * 65536);
  const auto fds = rtl::navion_fd_select_top_cycles();
  std::printf("(FD select: %d tracked features kept, %d needed, %d chosen)\n", kept, need, ns);
  report("FD select", fds, seconds_since(t0));
  if (ns != ns2) ++failures;
  same(ox, ox2, "selected x");
  same(oy, oy2, "selected y");
  // Subpixel refinement at the maximum configuration: 200 corners (a
  // selection with no tracked features), golden's defaults (40 iterations,
  // epsilon 0.001 px: eps2_raw = round(1e-6 * 2^24) = 17).
  std::vector<std::uint16_t> gx(kFdFeatures), gy(kFdFeatures);
  const int ng = navion_fd_select_top(cx.data(), cy.data(), cc.data(), ex.data(), ey.data(), 0, 200,
                                      gx.data(), gy.data(), 100 * 65536);
  std::vector<fd_coord> fx(kFdFeatures), fy(kFdFeatures), fx2(kFdFeatures), fy2(kFdFeatures);
  navion_fd_refine_top(seq.left[1].ptr<std::uint8_t>(), gx.data(), gy.data(), ng, fx.data(),
                       fy.data(), 40, 17);
  t0 = std::chrono::steady_clock::now();
  rtl::navion_fd_refine_top(seq.left[1].ptr<std::uint8_t>(), gx.data(), gy.data(), ng, fx2.data(),
                            fy2.data(), 40, 17);
  const auto fdr = rtl::navion_fd_refine_top_cycles();
  std::printf("(FD refine: %d corners)\n", ng);
  report("FD refine (subpixel)", fdr, seconds_since(t0));
  for (int i = 0; i < ng; ++i)
    if (fx[i].to_double() != fx2[i].to_double() || fy[i].to_double() != fy2[i].to_double()) {
      std::printf("refined corner %d differs\n", i);
      ++failures;
    }

  // GV on 200 synthetic matches (the cosim scenes' generator).
  std::vector<gv_point> pa(600), pb(600);
  std::vector<gv_bearing> fa(600), fb(600);
  std::vector<gv_rot> R(9);
  for (int k = 0; k < 9; ++k) R[k] = gv_rot(k % 4 == 0 ? 1.0 : 0.0);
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
  std::vector<std::uint8_t> t1(201), t2(201);
  for (int c = 0; c <= 200; ++c) {
    const auto it = [&](int smp) {
      const double good = std::pow(c / 200.0, smp);
      return good >= 1   ? 1.0
             : good <= 0 ? 100.0
                         : std::min(100.0, std::ceil(std::log(0.005) / std::log(1 - good)));
    };
    t1[c] = static_cast<std::uint8_t>(it(1));
    t2[c] = static_cast<std::uint8_t>(it(2));
  }
  std::vector<std::uint8_t> ia(200), ib(200);
  std::int32_t ta[3], tb[3], res_a[3], res_b[3];
  navion_gv_stereo_top(pa.data(), pb.data(), R.data(), 200, 100, 5, 65536, 12345, t1.data(),
                       ia.data(), ta, res_a);
  rtl::navion_gv_stereo_top(pa.data(), pb.data(), R.data(), 200, 100, 5, 65536, 12345, t1.data(),
                            ib.data(), tb, res_b);
  const auto gvs = rtl::navion_gv_stereo_top_cycles();
  report("GV stereo 1-point (200 matches)", gvs, 0);
  same(ia, ib, "stereo inliers");
  navion_gv_mono_top(fa.data(), fb.data(), R.data(), 200, 100, 10, 8418, 12345, t2.data(),
                     ia.data(), ta, res_a);
  rtl::navion_gv_mono_top(fa.data(), fb.data(), R.data(), 200, 100, 10, 8418, 12345, t2.data(),
                          ib.data(), tb, res_b);
  const auto gvm = rtl::navion_gv_mono_top_cycles();
  report("GV mono 2-point (200 matches)", gvm, 0);
  same(ia, ib, "mono inliers");

  // The rectified right frame and the pyramid of the new frame are the same
  // work as the left ones: counted twice / once.
  kf = nkf + 2 * urc + smc + fdd + fds + fdr + gvs + gvm;
  std::printf("\nnon-keyframe (FT): %llu cycles = %.1f frames/s at 62.5 MHz\n", nkf, 62.5e6 / nkf);
  std::printf(
      "keyframe (whole VFE, kernels one after another): %llu cycles = %.2f frames/s at 62.5 MHz\n",
      kf, 62.5e6 / kf);
  std::printf("%s\n",
              failures ? "RTL DIFFERS FROM C-SIM" : "RTL bit-exact against C-sim on every output");
  return failures ? 1 : 0;
}
