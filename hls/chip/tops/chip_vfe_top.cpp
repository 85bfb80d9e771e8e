#include "navion/chip/chip_vfe_top.h"

namespace {
// The front end's memories and its decoded parameters, held across calls.
navion::kernels::chip::vfe_state g_vfe;
navion::kernels::chip::vfe_params g_prm;
}  // namespace

extern "C" void navion_chip_vfe_top(
    int op, const std::uint32_t regs[navion::chip::kRegCount],
    const navion::kernels::ur::node maps[4 * navion::tops::kUrNodes], std::int64_t t_ns,
    const std::uint8_t left[navion::kernels::chip::kPixels],
    const std::uint8_t right[navion::kernels::chip::kPixels], const double R_bprev_bcurr[9],
    navion::kernels::chip::vfe_frame_out* out, navion::kernels::chip::track_memory* tracks) {
  using namespace navion::kernels::chip;
  if (op == kVfeOpConfigure) {
    regfile r;
    for (int i = 0; i < navion::chip::kRegCount; ++i) r[i] = regs[i];
    decode_vfe(r, g_prm);
    for (int k = 0; k < navion::tops::kUrNodes; ++k) {
      g_vfe.map_lx[k] = maps[k];
      g_vfe.map_ly[k] = maps[navion::tops::kUrNodes + k];
      g_vfe.map_rx[k] = maps[2 * navion::tops::kUrNodes + k];
      g_vfe.map_ry[k] = maps[3 * navion::tops::kUrNodes + k];
    }
    vfe_reset(g_vfe);
    return;
  }
  vfe_frame(g_vfe, g_prm, t_ns, left, right, R_bprev_bcurr, *out);
  *tracks = g_vfe.tracks;
}
