#include "navion/chip/chip_top.h"

namespace {

namespace kc = navion::kernels::chip;

// The chip's memories and decoded parameters, held across calls.
kc::vfe_state g_vfe;
kc::vfe_params g_vprm;
kc::ife_state g_ife;
navion::kernels::ife::imu_params g_iprm;
kc::be_chip_state g_be;
kc::be_config g_bcfg;
kc::be_features g_feat;  // the last keyframe's features
bool g_configured = false;
bool g_have_keyframe = false;  // g_feat holds a keyframe's features
bool g_have_frame = false;
std::int64_t g_last_ns = 0;

void window_out(kc::chip_frame_out& o) {
  const kc::be_window& w = g_be.w;
  o.initialized = kc::be_initialized(g_be) ? 1 : 0;
  o.window = w.n;
  o.first_id = g_be.first_id;
  for (int k = 0; k < w.n; ++k) {
    o.t[k] = g_be.t[k];
    o.x[k] = w.x[k];
  }
  if (w.n > 0) {
    const kc::be_state& x = w.x[w.n - 1];
    for (int k = 0; k < 9; ++k) o.R[k] = x.R[k];
    for (int k = 0; k < 3; ++k) o.p[k] = x.p[k];
  }
}

unsigned frame(std::int64_t t_ns, const std::uint8_t* left, const std::uint8_t* right,
               kc::chip_frame_out& o) {
  o.status = 0;
  o.be_keyframe = 0;
  o.finished = 0;
  if (g_have_frame && t_ns <= g_last_ns) {
    o.status = kc::kChipTimeOrder;
    return o.status;
  }
  g_have_frame = true;
  g_last_ns = t_ns;
  const bool init = kc::be_initialized(g_be);
  double bg[3] = {0.0, 0.0, 0.0}, ba[3] = {0.0, 0.0, 0.0};
  if (init) {
    const kc::be_state& x = g_be.w.x[g_be.w.n - 1];
    for (int k = 0; k < 3; ++k) bg[k] = x.bg[k], ba[k] = x.ba[k];
  }
  double R[9];
  kc::ife_frame(g_ife, g_iprm, t_ns, bg, ba, R, o.imu);
  kc::vfe_frame(g_vfe, g_vprm, t_ns, left, right, R, o.vfe);
  o.tracks = g_vfe.tracks;
  if (o.vfe.keyframe) {
    kc::detail::features_from_tracks(g_vfe.tracks, o.vfe.xn, g_vprm.stereo, g_bcfg.cam.f, g_feat);
    g_have_keyframe = true;
  }
  if (!init) {
    if (o.vfe.keyframe) {
      // For the host's initializer; the next interval starts at zero biases.
      o.keyframe_imu = g_ife.keyframe;
      const double z[3] = {0.0, 0.0, 0.0};
      kc::ife_start_interval(g_ife, z, z);
    }
    window_out(o);
    return o.status;
  }
  if (!o.vfe.keyframe) {
    // The newest state through local arrays: a sub-module takes whole
    // arrays, not a run-time element of the window or a field of a port.
    const kc::be_state& x = g_be.w.x[g_be.w.n - 1];
    double Ri[9], vi[3], pi[3], bg_i[3], ba_i[3], Rj[9], vj[3], pj[3];
    for (int k = 0; k < 9; ++k) Ri[k] = x.R[k];
    for (int k = 0; k < 3; ++k) {
      vi[k] = x.v[k];
      pi[k] = x.p[k];
      bg_i[k] = x.bg[k];
      ba_i[k] = x.ba[k];
    }
    kc::blk_ife_predict(g_ife.keyframe, g_iprm.gravity, Ri, vi, pi, bg_i, ba_i, Rj, vj, pj);
    for (int k = 0; k < 9; ++k) o.R[k] = Rj[k];
    for (int k = 0; k < 3; ++k) o.p[k] = pj[k];
    o.initialized = 1;
    o.window = 0;  // unchanged since the last keyframe
    return o.status;
  }
  kc::be_add_keyframe(g_be, g_bcfg, t_ns, g_ife.keyframe, g_feat, o.be, o.points, o.finished);
  if (!o.be.predicted) o.status |= kc::kChipWindowFull;
  o.be_keyframe = 1;
  window_out(o);
  const kc::be_state& x = g_be.w.x[g_be.w.n - 1];
  kc::ife_start_interval(g_ife, x.bg, x.ba);
  return o.status;
}

}  // namespace

extern "C" int navion_chip_top(int op, const std::uint32_t regs[navion::chip::kRegCount],
                               const navion::kernels::ur::node maps[4 * navion::tops::kUrNodes],
                               const navion::kernels::be::vision_camera* cam, int n_imu,
                               const std::int64_t imu_t[kc::kImuBlock],
                               const std::uint32_t imu_words[kc::kImuWords * kc::kImuBlock],
                               std::int64_t t_ns, const std::uint8_t left[kc::kPixels],
                               const std::uint8_t right[kc::kPixels], const kc::chip_init_in* init,
                               kc::chip_frame_out* out, kc::chip_points_out* points) {
  using namespace navion::kernels::chip;
  if (op == kChipOpConfigure) {
    regfile r;
    for (int i = 0; i < navion::chip::kRegCount; ++i) r[i] = regs[i];
    decode_vfe(r, g_vprm);
    decode_ife(r, g_iprm);
    const unsigned err = decode_be(r, g_bcfg.prm, g_bcfg.step, g_bcfg.ctl);
    g_bcfg.cam = *cam;
    for (int k = 0; k < navion::tops::kUrNodes; ++k) {
      g_vfe.map_lx[k] = maps[k];
      g_vfe.map_ly[k] = maps[navion::tops::kUrNodes + k];
      g_vfe.map_rx[k] = maps[2 * navion::tops::kUrNodes + k];
      g_vfe.map_ry[k] = maps[3 * navion::tops::kUrNodes + k];
    }
    vfe_reset(g_vfe);
    ife_reset(g_ife);
    be_reset(g_be);
    g_feat.count = 0;
    g_configured = true;
    g_have_keyframe = false;
    g_have_frame = false;
    g_last_ns = 0;
    return static_cast<int>(err);
  }
  if (!g_configured) return static_cast<int>(kChipNotConfigured);
  switch (op) {
    case kChipOpImu: {
      const int n = n_imu < 0 ? 0 : (n_imu > kImuBlock ? kImuBlock : n_imu);
      return ife_push(g_ife, n, imu_t, imu_words);
    }
    case kChipOpFrame:
      return static_cast<int>(frame(t_ns, left, right, *out));
    case kChipOpInitialize: {
      out->status = 0;
      out->be_keyframe = 0;
      out->finished = 0;
      if (!g_have_keyframe) {
        out->status = kChipNotReady;
        return static_cast<int>(out->status);
      }
      be_initialize(g_be, g_bcfg, init->t_ns, init->x0, init->info, g_feat, out->be);
      ife_start_interval(g_ife, init->x0.bg, init->x0.ba);
      window_out(*out);
      return 0;
    }
    case kChipOpFinish:
      points->count = be_active_points(g_be, g_bcfg, points->p);
      return 0;
    default:
      return 0;
  }
}
