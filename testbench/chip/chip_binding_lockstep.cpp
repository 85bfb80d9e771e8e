#include <cstdio>
#include <cstring>
#include <memory>
#include <stdexcept>
#include <string>

#include "navion/chip/chip_binding.h"

namespace navion::chip {

namespace {

namespace kc = kernels::chip;

std::uint64_t g_calls = 0;

// The first byte where two copies of one member differ, or -1.
long first_difference(const void* a, const void* b, std::size_t n) {
  const auto* x = static_cast<const unsigned char*>(a);
  const auto* y = static_cast<const unsigned char*>(b);
  for (std::size_t k = 0; k < n; ++k)
    if (x[k] != y[k]) return long(k);
  return -1;
}

// Appends "what differs at byte k of n (C-sim 0x.., RTL 0x..)" to `diff`.
void check(std::string& diff, const char* what, const void* c, const void* r, std::size_t n) {
  const long at = first_difference(c, r, n);
  if (at < 0) return;
  char buf[64];
  std::snprintf(buf, sizeof buf, " (C-sim 0x%02x, RTL 0x%02x)",
                unsigned(static_cast<const unsigned char*>(c)[at]),
                unsigned(static_cast<const unsigned char*>(r)[at]));
  diff += std::string(diff.empty() ? "" : "; ") + what + " differs at byte " + std::to_string(at) +
          " of " + std::to_string(n) + buf;
}

#define NAVION_LOCKSTEP_MEMBER(m) check(diff, "out." #m, &co->m, &ro->m, sizeof co->m)

int lockstep_top(int op, const std::uint32_t* regs, const kernels::ur::node* maps,
                 const kernels::be::vision_camera* cam, int n_imu, const std::int64_t* imu_t,
                 const std::uint32_t* imu_words, std::int64_t t_ns, const std::uint8_t* left,
                 const std::uint8_t* right, const kc::chip_init_in* init, kc::chip_frame_out* out,
                 kc::chip_points_out* points) {
  const ChipBinding* rtl = chip_rtl_binding();
  ++g_calls;
  // Both start from the caller's contents of the outputs (the top may read them back).
  std::unique_ptr<kc::chip_frame_out> co, ro;
  std::unique_ptr<kc::chip_points_out> cp, rp;
  if (out) {
    co = std::make_unique<kc::chip_frame_out>(*out);
    ro = std::make_unique<kc::chip_frame_out>(*out);
  }
  if (points) {
    cp = std::make_unique<kc::chip_points_out>(*points);
    rp = std::make_unique<kc::chip_points_out>(*points);
  }
  const int rc = navion_chip_top(op, regs, maps, cam, n_imu, imu_t, imu_words, t_ns, left, right,
                                 init, co.get(), cp.get());
  const int rr = rtl->top(op, regs, maps, cam, n_imu, imu_t, imu_words, t_ns, left, right, init,
                          ro.get(), rp.get());
  std::string diff;
  check(diff, "the return value", &rc, &rr, sizeof rc);
  if (out) {
    NAVION_LOCKSTEP_MEMBER(status);
    NAVION_LOCKSTEP_MEMBER(vfe);
    NAVION_LOCKSTEP_MEMBER(tracks);
    NAVION_LOCKSTEP_MEMBER(imu);
    NAVION_LOCKSTEP_MEMBER(initialized);
    NAVION_LOCKSTEP_MEMBER(be_keyframe);
    NAVION_LOCKSTEP_MEMBER(R);
    NAVION_LOCKSTEP_MEMBER(p);
    NAVION_LOCKSTEP_MEMBER(keyframe_imu);
    NAVION_LOCKSTEP_MEMBER(be);
    if (std::memcmp(&co->be, &ro->be, sizeof co->be) != 0) {
      // The first iteration's linearization counts, the usual first clue.
      std::string lin =
          " (iteration 0: landmarks by status, vision factors, IMU factors "
          "skipped: C-sim";
      for (int k = 0; k < 9; ++k) lin += " " + std::to_string(co->be.it[0].lin[k]);
      lin += ", RTL";
      for (int k = 0; k < 9; ++k) lin += " " + std::to_string(ro->be.it[0].lin[k]);
      diff += lin + ")";
    }
    NAVION_LOCKSTEP_MEMBER(window);
    NAVION_LOCKSTEP_MEMBER(first_id);
    NAVION_LOCKSTEP_MEMBER(t);
    NAVION_LOCKSTEP_MEMBER(x);
    NAVION_LOCKSTEP_MEMBER(finished);
    NAVION_LOCKSTEP_MEMBER(points);
  }
  if (points) check(diff, "points", cp.get(), rp.get(), sizeof *cp);
  if (!diff.empty())
    throw std::runtime_error("chip lockstep: call " + std::to_string(g_calls) + " (op " +
                             std::to_string(op) + ", t_ns " + std::to_string(t_ns) + "): " + diff);
  if (out) *out = *ro;
  if (points) *points = *rp;
  return rr;
}

#undef NAVION_LOCKSTEP_MEMBER

std::uint64_t lockstep_cycles() { return chip_rtl_binding()->cycles(); }
bool lockstep_trace_open(const char* path) { return chip_rtl_binding()->trace_open(path); }
void lockstep_trace_close() { chip_rtl_binding()->trace_close(); }

}  // namespace

const ChipBinding* chip_lockstep_binding() {
  const ChipBinding* rtl = chip_rtl_binding();
  if (!rtl) return nullptr;
  static const ChipBinding b{"lockstep",           &lockstep_top,         &lockstep_cycles,
                             &lockstep_trace_open, &lockstep_trace_close, rtl->qor_path,
                             rtl->busy_blocks,     rtl->busy_names,       rtl->busy_cycles};
  return &b;
}

}  // namespace navion::chip
