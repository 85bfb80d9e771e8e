// fp64_div and fp64_sqrt co-simulated against the host's divsd / sqrtsd:
// every pair (value) of edge values, then random corner-case operands,
// exponents aimed at subnormal and overflowing quotients, short significands
// (exact quotients and roots, halfway subnormal quotients). The units with
// 1, 2 (the default) and 4 result bits per cycle run side by side as
// independent streams over the same operand list, each starting its next
// operation in the cycle its previous result appears (II = latency); each
// result must appear exactly `latency` cycles after start, with valid low
// one cycle before. The run lasts until the default unit has done every
// operand; the others do as many as fit in that time.
#include <chrono>
#include <cmath>
#include <vector>

#include "Vfp64_iter_top.h"
#include "fp64_test_support.h"

namespace {
using namespace fp64test;
// The latency of BITS = 1, 2, 4 from the unit table; the harness starts
// each operation when the previous result appears, so II must equal it.
unsigned latency(const char* module, int bits) {
  const UnitTiming t = unit_timing(module, {{"BITS", bits}});
  EXPECT_EQ(t.ii, t.latency) << module << " BITS=" << bits;
  return t.latency;
}
constexpr size_t kRandom = 1050000;

// One iterative unit of the model and its progress through the operands.
struct Unit {
  const char* name;
  unsigned latency;
  CData* start;
  QData* a;
  QData* b;  // null for the square root
  const QData* r;
  const CData* valid;
  size_t next = 0;     // next operand index
  size_t current = 0;  // operand index in flight
  unsigned age = 0;    // cycles since its start
  bool busy = false;
};

// Runs the units until units[main] has done all n operands; host[k] is the
// expected result of operands (a[k], b[k]).
void run_streams(Clocked<Vfp64_iter_top>& sim, std::vector<Unit>& units, size_t main,
                 const std::vector<uint64_t>& a, const std::vector<uint64_t>& b,
                 const std::vector<uint64_t>& host, std::vector<Mismatches>& values,
                 Mismatches& timing) {
  const size_t n = a.size();
  while (units[main].next < n || units[main].busy) {
    for (Unit& u : units) {
      if (u.busy || u.next >= n || units[main].next >= n) continue;
      u.current = u.next++;
      *u.a = a[u.current];
      if (u.b) *u.b = b[u.current];
      *u.start = 1;
      u.busy = true;
      u.age = 0;
    }
    sim.tick();
    for (size_t i = 0; i < units.size(); ++i) {
      Unit& u = units[i];
      *u.start = 0;
      if (!u.busy) continue;
      ++u.age;
      const size_t k = u.current;
      if (u.age + 1 == u.latency)
        timing.check(*u.valid, 0, {{"a", a[k]}, {"b", b[k]}, {"age", u.age}});
      if (u.age == u.latency) {
        timing.check(*u.valid, 1, {{"a", a[k]}, {"b", b[k]}, {"age", u.age}});
        values[i].check(*u.r, host[k], {{"a", a[k]}, {"b", b[k]}});
        u.busy = false;
      }
    }
  }
}

void report(const char* what, const Clocked<Vfp64_iter_top>& sim,
            std::chrono::steady_clock::time_point t0) {
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("%s: %llu cycles in %.2f s (%.2f M cycles/s)\n", what,
              static_cast<unsigned long long>(sim.cycles()), s, sim.cycles() / s * 1e-6);
}

TEST(Fp64Div, BitExactAgainstHost) {
  expect_default_mxcsr();
  std::vector<uint64_t> a, b;
  const auto edges = edge_values();
  for (uint64_t x : edges)
    for (uint64_t y : edges) {
      a.push_back(x);
      b.push_back(y);
    }
  Gen g(0xD17);
  uint64_t constructed_ties = 0;
  for (size_t i = 0; i < kRandom; ++i) {
    uint64_t x = g.operand();
    uint64_t y;
    switch (g.below(6)) {
      case 0:
        y = g.targeted(x, -1);
        break;
      case 5: {  // a quotient exactly halfway between two subnormals: odd * 2^-1075
        const double mb = static_cast<double>((g.bits() >> 44) | 1);
        const double odd = static_cast<double>((g.bits() >> 32) | 1);
        const int eb = 1 + static_cast<int>(g.below(900));
        x = u(std::ldexp(odd * mb, eb - 1075)) | (g.bits() & kSign);
        y = u(std::ldexp(mb, eb)) | (g.bits() & kSign);
        ++constructed_ties;
        break;
      }
      case 1:  // exact quotient: x = q * y with short q and y
        y = make(g.bits() & 1, 1023 - 20 + g.below(40),
                 g.short_frac(static_cast<unsigned>(g.below(26))));
        x = host_mul(
            make(g.bits() & 1, 1 + g.below(2046), g.short_frac(static_cast<unsigned>(g.below(26)))),
            y);
        break;
      case 2:
        y = g.related(x);
        break;
      default:
        y = g.operand();
        break;
    }
    a.push_back(x);
    b.push_back(y);
  }

  std::vector<uint64_t> host(a.size());
  Coverage cov("div");
  for (size_t k = 0; k < a.size(); ++k) {
    host[k] = host_div(a[k], b[k]);
    cov.result64(host[k]);
  }

  Clocked<Vfp64_iter_top> sim;
  auto& m = sim.io();
  std::vector<Unit> units = {{"div BITS=1", latency("fp64_div", 1), &m.div1_start, &m.div1_a,
                              &m.div1_b, &m.div1_r, &m.div1_valid},
                             {"div BITS=2", latency("fp64_div", 2), &m.div2_start, &m.div2_a,
                              &m.div2_b, &m.div2_r, &m.div2_valid},
                             {"div BITS=4", latency("fp64_div", 4), &m.div4_start, &m.div4_a,
                              &m.div4_b, &m.div4_r, &m.div4_valid}};
  std::vector<Mismatches> div;
  for (const Unit& unit : units) div.emplace_back(unit.name);
  Mismatches timing("div valid");
  const auto t0 = std::chrono::steady_clock::now();
  run_streams(sim, units, 1, a, b, host, div, timing);
  report("fp64_div", sim, t0);
  for (const auto& mm : div) mm.summary();
  timing.summary();
  // Quotients cannot tie in the normal range; the subnormal ties are built.
  cov.tie(false);
  std::printf("div: %llu constructed subnormal halfway quotients\n",
              static_cast<unsigned long long>(constructed_ties));
  EXPECT_GE(constructed_ties, 1000u);
  cov.expect({kZero, kSubnormal, kNormal, kInf, kNaN}, 1000, 0);
  EXPECT_GE(div[1].checked(), 1000000u);
  EXPECT_GE(div[0].checked(), 500000u);
}

TEST(Fp64Sqrt, BitExactAgainstHost) {
  expect_default_mxcsr();
  std::vector<uint64_t> a = edge_values();
  Gen g(0x5A7);
  for (size_t i = 0; i < kRandom; ++i) {
    switch (g.below(4)) {
      case 0: {  // perfect squares of short significands (exact roots)
        const uint64_t r =
            make(0, 512 + g.below(1024), g.short_frac(static_cast<unsigned>(g.below(27))));
        a.push_back(host_mul(r, r));
        break;
      }
      case 1:
        a.push_back(make(0, g.below(3), g.bits()));
        break;  // subnormal and smallest normal
      default:
        a.push_back(g.coin() ? g.operand() : g.operand() & ~kSign);
        break;
    }
  }

  std::vector<uint64_t> host(a.size());
  const std::vector<uint64_t> none(a.size(), 0);
  Coverage cov("sqrt");
  for (size_t k = 0; k < a.size(); ++k) {
    host[k] = host_sqrt(a[k]);
    cov.result64(host[k]);
  }

  Clocked<Vfp64_iter_top> sim;
  auto& m = sim.io();
  std::vector<Unit> units = {{"sqrt BITS=1", latency("fp64_sqrt", 1), &m.sqrt1_start, &m.sqrt1_a,
                              nullptr, &m.sqrt1_r, &m.sqrt1_valid},
                             {"sqrt BITS=2", latency("fp64_sqrt", 2), &m.sqrt2_start, &m.sqrt2_a,
                              nullptr, &m.sqrt2_r, &m.sqrt2_valid},
                             {"sqrt BITS=4", latency("fp64_sqrt", 4), &m.sqrt4_start, &m.sqrt4_a,
                              nullptr, &m.sqrt4_r, &m.sqrt4_valid}};
  std::vector<Mismatches> sq;
  for (const Unit& unit : units) sq.emplace_back(unit.name);
  Mismatches timing("sqrt valid");
  const auto t0 = std::chrono::steady_clock::now();
  run_streams(sim, units, 1, a, none, host, sq, timing);
  report("fp64_sqrt", sim, t0);
  for (const auto& mm : sq) mm.summary();
  timing.summary();
  // Roots are never subnormal and never tie.
  cov.expect({kZero, kNormal, kInf, kNaN}, 1000, 0);
  EXPECT_GE(sq[1].checked(), 1000000u);
  EXPECT_GE(sq[0].checked(), 500000u);
}

}  // namespace

namespace {
// A start while busy abandons the operation in flight: the unit delivers the
// new operation's result `latency` cycles after the new start, valid stays
// low until then, and afterwards r and valid hold for as long as no start
// comes.
TEST(Fp64Iterative, RestartWhileBusyAndHold) {
  expect_default_mxcsr();
  Clocked<Vfp64_iter_top> sim;
  auto& m = sim.io();
  struct Port {
    const char* name;
    unsigned latency;
    CData* start;
    QData* a;
    QData* b;
    const QData* r;
    const CData* valid;
  };
  const Port ports[] = {{"div BITS=1", latency("fp64_div", 1), &m.div1_start, &m.div1_a, &m.div1_b,
                         &m.div1_r, &m.div1_valid},
                        {"div BITS=2", latency("fp64_div", 2), &m.div2_start, &m.div2_a, &m.div2_b,
                         &m.div2_r, &m.div2_valid},
                        {"div BITS=4", latency("fp64_div", 4), &m.div4_start, &m.div4_a, &m.div4_b,
                         &m.div4_r, &m.div4_valid},
                        {"sqrt BITS=1", latency("fp64_sqrt", 1), &m.sqrt1_start, &m.sqrt1_a,
                         nullptr, &m.sqrt1_r, &m.sqrt1_valid},
                        {"sqrt BITS=2", latency("fp64_sqrt", 2), &m.sqrt2_start, &m.sqrt2_a,
                         nullptr, &m.sqrt2_r, &m.sqrt2_valid},
                        {"sqrt BITS=4", latency("fp64_sqrt", 4), &m.sqrt4_start, &m.sqrt4_a,
                         nullptr, &m.sqrt4_r, &m.sqrt4_valid}};
  Gen g(0x4E5);
  for (const Port& p : ports) {
    Mismatches values(std::string(p.name) + " after restart"),
        timing(std::string(p.name) + " valid");
    const auto issue = [&](uint64_t x, uint64_t y) {
      *p.a = x;
      if (p.b) *p.b = y;
      *p.start = 1;
      sim.tick();
      *p.start = 0;
    };
    for (int rep = 0; rep < 3000; ++rep) {
      const uint64_t x0 = g.operand(), y0 = g.operand(), x1 = g.operand(), y1 = g.operand();
      issue(x0, y0);
      const unsigned busy =
          static_cast<unsigned>(g.below(p.latency - 1));  // 0 .. latency - 2 more cycles
      for (unsigned c = 0; c < busy; ++c) sim.tick();
      issue(x1, y1);  // restart
      for (unsigned c = 1; c < p.latency; ++c) {
        timing.check(*p.valid, 0, {{"cycle", c}, {"a", x1}, {"b", y1}});
        sim.tick();
      }
      const uint64_t host = p.b ? host_div(x1, y1) : host_sqrt(x1);
      timing.check(*p.valid, 1, {{"a", x1}, {"b", y1}});
      values.check(*p.r, host, {{"a", x1}, {"b", y1}, {"abandoned a", x0}, {"after", busy + 1}});
      const unsigned hold = static_cast<unsigned>(g.below(3 * p.latency));
      for (unsigned c = 0; c < hold; ++c) sim.tick();
      timing.check(*p.valid, 1, {{"held", hold}, {"a", x1}});
      values.check(*p.r, host, {{"held", hold}, {"a", x1}, {"b", y1}});
    }
    values.summary();
    timing.summary();
  }
}
}  // namespace
