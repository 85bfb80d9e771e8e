// The conversions co-simulated against the host: binary64 to 32/64-bit
// signed/unsigned integers (cvttsd2si and clang's unsigned sequences, and
// the C casts where they are defined), integers to binary64 (cvtsi2sd, the C
// cast for uint64) and binary32 <-> binary64 (cvtss2sd, cvtsd2ss); all
// variants of a direction run side by side on the same operands.
#include <bit>
#include <chrono>
#include <cmath>
#include <vector>

#include "Vfp64_pipe_top.h"
#include "fp64_test_support.h"

namespace {
using namespace fp64test;

// The latency shared by the variants of one conversion (one model drives
// them side by side); each must be fully pipelined.
unsigned common_latency(const char* module, std::initializer_list<nlohmann::json> variants) {
  unsigned latency = 0;
  for (const auto& params : variants) {
    const UnitTiming t = unit_timing(module, params);
    EXPECT_EQ(t.ii, 1u) << module << " " << params.dump();
    if (latency == 0) latency = t.latency;
    EXPECT_EQ(t.latency, latency) << module << " " << params.dump()
                                  << ": the variants' latencies differ";
  }
  return latency;
}
const std::initializer_list<nlohmann::json> kIntVariants = {{{"W", 32}, {"SIGNED", 1}},
                                                            {{"W", 32}, {"SIGNED", 0}},
                                                            {{"W", 64}, {"SIGNED", 1}},
                                                            {{"W", 64}, {"SIGNED", 0}}};
constexpr size_t kRandom = 1200000;

void report(const char* what, const Clocked<Vfp64_pipe_top>& sim,
            std::chrono::steady_clock::time_point t0) {
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%s: %llu cycles in %.2f s (%.2f M cycles/s)\n", what,
              static_cast<unsigned long long>(sim.cycles()), s, sim.cycles() / s * 1e-6);
}

// Doubles around the integer range limits and of integer-sized magnitude.
uint64_t to_int_operand(Gen& g) {
  static constexpr double kLimits[] = {
      0.0, 1.0, 2147483648.0, 4294967296.0, 9223372036854775808.0, 18446744073709551616.0};
  const uint64_t s = g.bits() & 1;
  switch (g.below(5)) {
    case 0:
      return g.operand();
    case 1: {  // a few ulps around a limit
      const uint64_t lim = u(kLimits[g.below(std::size(kLimits))]);
      return (s << 63) | (lim + g.below(9) - 4);
    }
    case 2:
      return make(s, 1023 - 2 + g.below(70), g.bits());  // |x| in [0.25, 2^68)
    case 3:
      return make(s, 1023 + g.below(64), g.short_frac(static_cast<unsigned>(g.below(53))));
    default:
      return make(s, 1000 + g.below(23), g.bits());  // below one
  }
}

TEST(Fp64ToInt, BitExactAgainstHost) {
  expect_default_mxcsr();
  const unsigned latency = common_latency("fp64_to_int", kIntVariants);
  std::vector<uint64_t> x = edge_values();
  Gen g(0x701);
  for (size_t i = 0; i < kRandom; ++i) x.push_back(to_int_operand(g));

  Clocked<Vfp64_pipe_top> sim;
  auto& m = sim.io();
  Mismatches s32("fptosi i32"), u32("fptoui i32"), s64("fptosi i64"), u64("fptoui i64"),
      ccast("C cast in range");
  const auto t0 = std::chrono::steady_clock::now();
  run_pipelined(
      sim, x.size(), latency, [&](size_t t) { m.d = x[t]; },
      [&](size_t k) {
        const uint64_t a = x[k];
        s32.check(m.to_s32, static_cast<uint32_t>(host_cvttsd2si32(a)), {{"a", a}});
        u32.check(m.to_u32, host_fptoui32(a), {{"a", a}});
        s64.check(m.to_s64, static_cast<uint64_t>(host_cvttsd2si64(a)), {{"a", a}});
        u64.check(m.to_u64, host_fptoui64(a), {{"a", a}});
        // Where C defines the cast, the host reference is the cast itself.
        const double v = std::trunc(d(a));
        if (v >= -2147483648.0 && v < 2147483648.0)
          ccast.check(m.to_s32, static_cast<uint32_t>(static_cast<int32_t>(d(a))), {{"a", a}});
        if (v >= 0.0 && v < 4294967296.0)
          ccast.check(m.to_u32, static_cast<uint32_t>(d(a)), {{"a", a}});
        if (v >= -9223372036854775808.0 && v < 9223372036854775808.0)
          ccast.check(m.to_s64, static_cast<uint64_t>(static_cast<int64_t>(d(a))), {{"a", a}});
        if (v >= 0.0 && v < 18446744073709551616.0)
          ccast.check(m.to_u64, static_cast<uint64_t>(d(a)), {{"a", a}});
      });
  report("fp64_to_int", sim, t0);
  for (const auto* mm : {&s32, &u32, &s64, &u64, &ccast}) mm->summary();
  EXPECT_GE(u64.checked(), 1000000u);
  EXPECT_GE(ccast.checked(), 1000000u);
}

TEST(Fp64FromInt, BitExactAgainstHost) {
  expect_default_mxcsr();
  const unsigned latency = common_latency("fp64_from_int", kIntVariants);
  std::vector<uint64_t> x = {0,
                             1,
                             ~0ull,
                             0x8000000000000000ull,
                             0x7FFFFFFFFFFFFFFFull,
                             0x80000000ull,
                             0x7FFFFFFFull,
                             0xFFFFFFFFull,
                             0x0020000000000001ull,
                             0x0020000000000003ull,
                             0xFFDFFFFFFFFFFFFFull};
  Gen g(0xF10);
  for (size_t i = 0; i < kRandom; ++i) {
    uint64_t v = g.bits() >> g.below(64);
    if (g.below(4) == 0) {  // a halfway or near-halfway pattern below the kept 53 bits
      const unsigned sh = 1 + static_cast<unsigned>(g.below(11));
      v = (v << sh) | (1ull << (sh - 1)) | (g.coin() ? 0 : g.below(2));
    }
    x.push_back(g.coin() ? v : ~v + 1);
  }

  Clocked<Vfp64_pipe_top> sim;
  auto& m = sim.io();
  Mismatches s32("sitofp i32"), u32("uitofp i32"), s64("sitofp i64"), u64("uitofp i64");
  Coverage cov("uitofp i64");
  // A 64-bit magnitude rounds at a tie when the bits below its top 53 are 100...0.
  const auto tie64 = [](uint64_t v) {
    const int len = 64 - std::countl_zero(v);
    if (len <= 53) return false;
    const uint64_t below = v & ((1ull << (len - 53)) - 1);
    return below == 1ull << (len - 54);
  };
  const auto t0 = std::chrono::steady_clock::now();
  run_pipelined(
      sim, x.size(), latency, [&](size_t t) { m.i = x[t]; },
      [&](size_t k) {
        const uint64_t v = x[k];
        s32.check(m.from_s32, host_cvtsi2sd64(static_cast<int32_t>(static_cast<uint32_t>(v))),
                  {{"x", v}});
        u32.check(m.from_u32, host_cvtsi2sd64(static_cast<uint32_t>(v)), {{"x", v}});
        s64.check(m.from_s64, host_cvtsi2sd64(static_cast<int64_t>(v)), {{"x", v}});
        u64.check(m.from_u64, u(static_cast<double>(v)), {{"x", v}});
        cov.result64(u(static_cast<double>(v)));
        cov.tie(tie64(v));
      });
  report("fp64_from_int", sim, t0);
  for (const auto* mm : {&s32, &u32, &s64, &u64}) mm->summary();
  EXPECT_GE(u64.checked(), 1000000u);
  cov.expect({kZero, kNormal}, 1000, 1000);
}

// Binary32 operands: every category, any pattern.
uint32_t f32_operand(Gen& g) {
  const uint32_t s = static_cast<uint32_t>(g.bits() & 1) << 31;
  const uint32_t r = static_cast<uint32_t>(g.bits());
  switch (g.below(6)) {
    case 0:
      return r;
    case 1:
      return s | (r & 0x007FFFFFu) >> g.below(23);  // subnormal or zero
    case 2:
      return s | 0x7F800000u | (g.coin() ? 0u : r & 0x007FFFFFu);  // inf or NaN
    case 3:
      return s | 0x7F800000u | (r & 0x003FFFFFu) | 1u;  // signalling NaN
    default:
      return s | ((1 + static_cast<uint32_t>(g.below(254))) << 23) | (r & 0x007FFFFFu);
  }
}

// Binary64 operands around the binary32 range, with halfway fractions.
uint64_t to_f32_operand(Gen& g) {
  const uint64_t s = g.bits() & 1;
  const uint64_t e = 896 - 30 + g.below(290);  // binary32 subnormals .. overflow
  switch (g.below(5)) {
    case 0:
      return g.operand();
    case 1:
      return make(s, e, (g.bits() & ~0x1FFFFFFFull) | 0x10000000ull);  // tie
    case 2:
      return make(s, e,
                  (g.bits() & ~0x1FFFFFFFull) | 0x10000000ull | (g.coin() ? 1 : 0x0FFFFFFFull));
    case 3:
      return make(s, 0x7FF, g.bits() | (g.coin() ? kQuiet : 1));  // NaN
    default:
      return make(s, e, g.bits());
  }
}

TEST(Fp64Binary32, BitExactAgainstHost) {
  expect_default_mxcsr();
  const unsigned to_f32 = common_latency("fp64_to_f32", {nlohmann::json::object()});
  const unsigned from_f32 = common_latency("fp64_from_f32", {nlohmann::json::object()});
  std::vector<uint32_t> f = {0,           0x80000000u, 1,           0x007FFFFFu,
                             0x00800000u, 0x7F7FFFFFu, 0x7F800000u, 0xFF800000u,
                             0x7FC00000u, 0x7F800001u, 0xFFBFFFFFu};
  std::vector<uint64_t> x = edge_values();
  Gen g(0xF32);
  while (f.size() < x.size()) f.push_back(f32_operand(g));
  while (x.size() < f.size()) x.push_back(to_f32_operand(g));
  for (size_t i = 0; i < kRandom; ++i) {
    f.push_back(f32_operand(g));
    x.push_back(to_f32_operand(g));
  }

  Clocked<Vfp64_pipe_top> sim;
  auto& m = sim.io();
  Mismatches ext("fpext"), trunc("fptrunc");
  Coverage ext_cov("fpext"), trunc_cov("fptrunc");
  const auto t0 = std::chrono::steady_clock::now();
  run_pipelined_multi(
      sim, x.size(), {to_f32, from_f32},
      [&](size_t t) {
        m.d = x[t];
        m.f = f[t];
      },
      [&](size_t unit, size_t k) {
        if (unit == 0) {
          const uint32_t host = host_cvtsd2ss(x[k]);
          trunc.check(m.to_f32, host, {{"a", x[k]}});
          trunc_cov.result32(host);
          // A tie at binary32 precision in the normal binary32 range.
          const uint64_t e = (x[k] >> 52) & 0x7FF;
          trunc_cov.tie(e > 896 && e < 1151 && (x[k] & 0x1FFFFFFFull) == 0x10000000ull);
        } else {
          const uint64_t host = host_cvtss2sd(f[k]);
          ext.check(m.from_f32, host, {{"a", f[k]}});
          ext_cov.result64(host);
        }
      });
  report("fp64_f32", sim, t0);
  ext.summary();
  trunc.summary();
  ext_cov.expect({kZero, kNormal, kInf, kNaN}, 1000, 0);
  trunc_cov.expect({kZero, kSubnormal, kNormal, kInf, kNaN}, 1000, 1000);
  EXPECT_GE(trunc.checked(), 1000000u);
  EXPECT_GE(ext.checked(), 1000000u);
}

}  // namespace
