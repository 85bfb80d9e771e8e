// Shared pieces of the binary64 operator co-simulations: the host reference
// (x86-64 SSE2 instructions through inline assembly, so operand order and
// NaN rules are the instruction's, not the compiler's choice), operand
// generators aimed at the corner cases, a clocked driver for a Verilated
// model and a failure log that prints operands and both results in hex.
#pragma once

#include <gtest/gtest.h>
#include <xmmintrin.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <nlohmann/json.hpp>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>
#include <verilated.h>

namespace fp64test {

// ---------------------------------------------------------------- host ops
inline double d(uint64_t x) { return std::bit_cast<double>(x); }
inline uint64_t u(double x) { return std::bit_cast<uint64_t>(x); }
inline float f32(uint32_t x) { return std::bit_cast<float>(x); }
inline uint32_t u32(float x) { return std::bit_cast<uint32_t>(x); }

inline uint64_t host_add(uint64_t a, uint64_t b) {
  double x = d(a);
  const double y = d(b);
  asm("addsd %1, %0" : "+x"(x) : "x"(y));
  return u(x);
}
inline uint64_t host_sub(uint64_t a, uint64_t b) {
  double x = d(a);
  const double y = d(b);
  asm("subsd %1, %0" : "+x"(x) : "x"(y));
  return u(x);
}
inline uint64_t host_mul(uint64_t a, uint64_t b) {
  double x = d(a);
  const double y = d(b);
  asm("mulsd %1, %0" : "+x"(x) : "x"(y));
  return u(x);
}
inline uint64_t host_div(uint64_t a, uint64_t b) {
  double x = d(a);
  const double y = d(b);
  asm("divsd %1, %0" : "+x"(x) : "x"(y));
  return u(x);
}
inline uint64_t host_sqrt(uint64_t a) {
  double x;
  const double y = d(a);
  asm("sqrtsd %1, %0" : "=x"(x) : "x"(y));
  return u(x);
}
inline int64_t host_cvttsd2si64(uint64_t a) {
  int64_t r;
  const double y = d(a);
  asm("cvttsd2si %1, %0" : "=r"(r) : "x"(y));
  return r;
}
inline int32_t host_cvttsd2si32(uint64_t a) {
  int32_t r;
  const double y = d(a);
  asm("cvttsd2si %1, %0" : "=r"(r) : "x"(y));
  return r;
}
inline uint64_t host_cvtsi2sd64(int64_t x) {
  double r = 0.0;
  asm("cvtsi2sdq %1, %0" : "+x"(r) : "r"(x));
  return u(r);
}
inline uint64_t host_cvtss2sd(uint32_t a) {
  double r;
  const float y = f32(a);
  asm("cvtss2sd %1, %0" : "=x"(r) : "x"(y));
  return u(r);
}
inline uint32_t host_cvtsd2ss(uint64_t a) {
  float r;
  const double y = d(a);
  asm("cvtsd2ss %1, %0" : "=x"(r) : "x"(y));
  return u32(r);
}
// double -> uint64 as clang emits it for x86-64 without AVX-512:
// cvttsd2si(x) | (cvttsd2si(x - 2^63) & (cvttsd2si(x) >> 63)).
inline uint64_t host_fptoui64(uint64_t a) {
  const int64_t lo = host_cvttsd2si64(a);
  const int64_t hi = host_cvttsd2si64(host_sub(a, u(9223372036854775808.0)));
  return static_cast<uint64_t>(lo) | (static_cast<uint64_t>(hi) & static_cast<uint64_t>(lo >> 63));
}
// double -> uint32 as clang emits it: the low half of the 64-bit conversion.
inline uint32_t host_fptoui32(uint64_t a) { return static_cast<uint32_t>(host_cvttsd2si64(a)); }

// The comparison as C evaluates it: {un, lt, gt, eq}.
inline unsigned host_relation(uint64_t a, uint64_t b) {
  const double x = d(a), y = d(b);
  const bool un = (x != x) || (y != y);
  return (un ? 8u : 0u) | (x < y ? 4u : 0u) | (x > y ? 2u : 0u) | (x == y ? 1u : 0u);
}
// The LLVM fcmp predicates (encoding of llvm::CmpInst::Predicate), each
// written as the C expression clang lowers to it.
inline bool host_fcmp(unsigned pred, uint64_t a, uint64_t b) {
  const double x = d(a), y = d(b);
  const bool uno = (x != x) || (y != y);
  switch (pred) {
    case 0:
      return false;
    case 1:
      return x == y;  // oeq
    case 2:
      return x > y;  // ogt
    case 3:
      return x >= y;  // oge
    case 4:
      return x < y;  // olt
    case 5:
      return x <= y;  // ole
    case 6:
      return x < y || x > y;  // one
    case 7:
      return !uno;  // ord
    case 8:
      return uno;  // uno
    case 9:
      return x == y || uno;  // ueq
    case 10:
      return !(x <= y);  // ugt
    case 11:
      return !(x < y);  // uge
    case 12:
      return !(x >= y);  // ult
    case 13:
      return !(x > y);  // ule
    case 14:
      return x != y;  // une
    default:
      return true;
  }
}

// The host must round to nearest with subnormals kept (no FTZ / DAZ).
inline void expect_default_mxcsr() {
  const unsigned csr = _mm_getcsr();
  ASSERT_EQ(csr & 0x6000u, 0u) << "MXCSR rounding mode is not round to nearest: " << std::hex
                               << csr;
  ASSERT_EQ(csr & 0x8040u, 0u) << "MXCSR flushes subnormals (FTZ/DAZ): " << std::hex << csr;
}

// --------------------------------------------------------------- operands
constexpr uint64_t kSign = 0x8000000000000000ull;
constexpr uint64_t kFrac = 0x000FFFFFFFFFFFFFull;
constexpr uint64_t kQuiet = 0x0008000000000000ull;

inline uint64_t make(uint64_t sign, uint64_t exp, uint64_t frac) {
  return (sign << 63) | ((exp & 0x7FF) << 52) | (frac & kFrac);
}

class Gen {
 public:
  explicit Gen(uint64_t seed) : rng_(seed) {}
  uint64_t bits() { return rng_(); }
  uint64_t below(uint64_t n) { return rng_() % n; }
  bool coin() { return (rng_() & 1) != 0; }
  // A fraction with only its top k bits random (k = 0..52): short
  // significands make exact and halfway results of products and sums.
  uint64_t short_frac(unsigned k) { return k == 0 ? 0 : (bits() & kFrac) >> (52 - k) << (52 - k); }

  // One operand from the corner-case categories and random patterns.
  uint64_t operand() {
    const uint64_t s = bits() & 1;
    switch (below(16)) {
      case 0:
        return bits();  // any pattern
      case 1:
        return make(s, 0, 0);  // +-0
      case 2:
        return make(s, 0, bits() | 1);  // subnormal
      case 3:
        return make(s, 0, bits() >> (12 + below(52)) | 1);  // small subnormal
      case 4: {                                             // boundaries
        static constexpr uint64_t kEdges[] = {
            0x0000000000000001ull, 0x000FFFFFFFFFFFFFull, 0x0010000000000000ull,
            0x0010000000000001ull, 0x7FEFFFFFFFFFFFFFull, 0x7FEFFFFFFFFFFFFEull,
            0x3FF0000000000000ull, 0x3FEFFFFFFFFFFFFFull, 0x3FF0000000000001ull,
            0x7FE0000000000000ull, 0x001FFFFFFFFFFFFFull, 0x4340000000000000ull};
        return (s << 63) | kEdges[below(std::size(kEdges))];
      }
      case 5:
        return make(s, 0x7FF, 0);  // inf
      case 6:
        return make(s, 0x7FF, kQuiet | bits());  // quiet NaN
      case 7:
        return make(s, 0x7FF, (bits() & (kFrac >> 1)) | 1);  // signalling NaN
      case 8:
      case 9:
        return make(s, 1 + below(2046), bits());  // any normal
      case 10:
      case 11:
        return make(s, 1023 - 40 + below(80), bits());  // near 1
      case 12:
      case 13:
        return make(s, 1 + below(2046), short_frac(static_cast<unsigned>(below(53))));
      case 14:
        return make(s, below(64), bits());  // tiny
      default:
        return make(s, 2046 - below(64), bits());  // huge
    }
  }

  // A second operand related to a: close exponents (cancellation, ties),
  // a itself or its negation, neighbours, or an independent operand.
  uint64_t related(uint64_t a) {
    const uint64_t s = bits() & 1;
    const uint64_t ea = (a >> 52) & 0x7FF;
    switch (below(8)) {
      case 0:
        return a;
      case 1:
        return a ^ kSign;
      case 2:
        return a + (below(5)) - 2;  // a few ulps away
      case 3: {                     // exponent within 3
        const int64_t e = static_cast<int64_t>(ea) + static_cast<int64_t>(below(7)) - 3;
        return make(s, static_cast<uint64_t>(std::clamp<int64_t>(e, 0, 2046)), bits());
      }
      case 4: {  // exponent within 60, short
        const int64_t e = static_cast<int64_t>(ea) + static_cast<int64_t>(below(121)) - 60;
        return make(s, static_cast<uint64_t>(std::clamp<int64_t>(e, 0, 2046)),
                    short_frac(static_cast<unsigned>(below(53))));
      }
      case 5:
        return (a & ~kFrac) | (bits() & kFrac);  // same exponent
      default:
        return operand();
    }
  }

  // An operand whose exponent puts a * b (product, sign +1) or a / b
  // (sign -1) near the subnormal or overflow boundary.
  uint64_t targeted(uint64_t a, int sign) {
    const int64_t ea = static_cast<int64_t>((a >> 52) & 0x7FF);
    const int64_t target =
        coin() ? -60 + static_cast<int64_t>(below(70)) : 2040 + static_cast<int64_t>(below(12));
    const int64_t eb = sign > 0 ? target - ea + 1023 : ea - target + 1023;
    const uint64_t frac = coin() ? bits() : short_frac(static_cast<unsigned>(below(30)));
    return make(bits() & 1, static_cast<uint64_t>(std::clamp<int64_t>(eb, 0, 2046)), frac);
  }

 private:
  std::mt19937_64 rng_;
};

// ------------------------------------------------------ the unit table
// Latency and initiation interval of a module and parameter set, from
// fp64_units.json (the table the compiler reads), so the tests check it.
struct UnitTiming {
  unsigned latency = 0;
  unsigned ii = 0;
};
inline UnitTiming unit_timing(const std::string& module,
                              const nlohmann::json& params = nlohmann::json::object()) {
  std::ifstream in(NAVION_FP64_UNITS_JSON);
  if (!in) throw std::runtime_error(std::string("cannot read ") + NAVION_FP64_UNITS_JSON);
  const nlohmann::json table = nlohmann::json::parse(in);
  for (const auto& u : table.at("units"))
    if (u.at("module") == module && u.at("params") == params)
      return {u.at("latency").get<unsigned>(), u.at("ii").get<unsigned>()};
  throw std::runtime_error(std::string(NAVION_FP64_UNITS_JSON) + ": no entry for " + module + " " +
                           params.dump());
}

// --------------------------------------------------------------- driving
template <class Model>
class Clocked {
 public:
  Clocked() : ctx_(), m_(&ctx_) {
    m_.clk = 0;
    m_.eval();
  }
  Model& io() { return m_; }
  void tick() {
    m_.clk = 1;
    m_.eval();
    m_.clk = 0;
    m_.eval();
    ++cycles_;
  }
  uint64_t cycles() const { return cycles_; }

 private:
  VerilatedContext ctx_;
  Model m_;
  uint64_t cycles_ = 0;
};

inline std::string hex(uint64_t x) {
  char buf[24];
  std::snprintf(buf, sizeof buf, "0x%016llx", static_cast<unsigned long long>(x));
  return buf;
}

// Counts mismatches and reports the first few with operands and results.
class Mismatches {
 public:
  explicit Mismatches(std::string op) : op_(std::move(op)) {}
  // operands: names and values, e.g. {"a", a}, {"b", b}.
  void check(uint64_t rtl, uint64_t host,
             std::initializer_list<std::pair<const char*, uint64_t>> operands) {
    ++checked_;
    if (rtl == host) return;
    if (++count_ <= 10) {
      std::string what = op_;
      for (const auto& [name, value] : operands) what += std::string(" ") + name + "=" + hex(value);
      ADD_FAILURE() << what << " -> rtl " << hex(rtl) << " host " << hex(host);
    }
  }
  uint64_t count() const { return count_; }
  uint64_t checked() const { return checked_; }
  void summary() const {
    std::printf("%s: %llu results checked, %llu mismatches\n", op_.c_str(),
                static_cast<unsigned long long>(checked_), static_cast<unsigned long long>(count_));
    EXPECT_EQ(count_, 0u) << op_ << ": " << count_ << " of " << checked_
                          << " results differ from the host";
  }

 private:
  std::string op_;
  uint64_t count_ = 0;
  uint64_t checked_ = 0;
};

// ------------------------------------------------------------- coverage
// Counts what the operands exercised, by the class of the host's result and
// by exact halfway cases, so a weakened generator fails the test too.
enum ResultClass { kZero, kSubnormal, kNormal, kInf, kNaN, kClasses };
inline ResultClass classify64(uint64_t r) {
  const uint64_t e = (r >> 52) & 0x7FF, f = r & kFrac;
  if (e == 0) return f == 0 ? kZero : kSubnormal;
  if (e == 0x7FF) return f == 0 ? kInf : kNaN;
  return kNormal;
}
inline ResultClass classify32(uint32_t r) {
  const uint32_t e = (r >> 23) & 0xFF, f = r & 0x7FFFFFu;
  if (e == 0) return f == 0 ? kZero : kSubnormal;
  if (e == 0xFF) return f == 0 ? kInf : kNaN;
  return kNormal;
}

// True when the exact value s + err (err the exact rounding error of s,
// err != 0) lies halfway between s and its neighbour towards err.
inline bool halfway(double s, double err) {
  if (err == 0.0 || std::isinf(s) || std::isnan(s)) return false;
  const double other = std::nextafter(s, err > 0 ? INFINITY : -INFINITY);
  return !std::isinf(other) && 2.0 * err == other - s;
}
// a + b rounded to nearest was a tie (TwoSum gives the exact error).
inline bool add_tie(uint64_t a, uint64_t b) {
  const double x = d(a), y = d(b), s = d(host_add(a, b));
  if (std::isinf(s) || std::isnan(s)) return false;
  const double bb = s - x;
  return halfway(s, (x - (s - bb)) + (y - bb));
}
// a * b was a tie; the fma error is exact away from the subnormal range.
inline bool mul_tie(uint64_t a, uint64_t b) {
  const double x = d(a), y = d(b), p = d(host_mul(a, b));
  if (std::isinf(p) || std::isnan(p) || std::fabs(p) < 0x1p-960) return false;
  return halfway(p, std::fma(x, y, -p));
}

class Coverage {
 public:
  explicit Coverage(std::string op) : op_(std::move(op)) {}
  void result64(uint64_t r) { ++count_[classify64(r)]; }
  void result32(uint32_t r) { ++count_[classify32(r)]; }
  void tie(bool t) { ties_ += t ? 1 : 0; }
  // Every class in `need` must have been produced at least `min` times, and
  // at least `min_ties` halfway cases seen.
  void expect(std::initializer_list<ResultClass> need, uint64_t min, uint64_t min_ties) const {
    static constexpr const char* kNames[] = {"zero", "subnormal", "normal", "inf", "NaN"};
    std::printf("%s coverage:", op_.c_str());
    for (int c = 0; c < kClasses; ++c)
      std::printf(" %s %llu", kNames[c], static_cast<unsigned long long>(count_[c]));
    std::printf(", halfway %llu\n", static_cast<unsigned long long>(ties_));
    for (ResultClass c : need)
      EXPECT_GE(count_[c], min) << op_ << ": too few " << kNames[c] << " results";
    EXPECT_GE(ties_, min_ties) << op_ << ": too few halfway cases";
  }

 private:
  std::string op_;
  uint64_t count_[kClasses] = {};
  uint64_t ties_ = 0;
};

// Values whose every pair is checked: zeros, subnormal and normal
// boundaries, ones and their neighbours, infinities, quiet and signalling
// NaNs with payloads, both signs.
inline std::vector<uint64_t> edge_values() {
  static constexpr uint64_t kMagnitudes[] = {
      0x0000000000000000ull, 0x0000000000000001ull, 0x0000000000000003ull, 0x000FFFFFFFFFFFFFull,
      0x0008000000000000ull, 0x0010000000000000ull, 0x0010000000000001ull, 0x001FFFFFFFFFFFFFull,
      0x3CA0000000000000ull, 0x3CB0000000000000ull, 0x3FE0000000000000ull, 0x3FEFFFFFFFFFFFFFull,
      0x3FF0000000000000ull, 0x3FF0000000000001ull, 0x3FF8000000000000ull, 0x4000000000000000ull,
      0x4008000000000000ull, 0x4330000000000000ull, 0x4340000000000000ull, 0x43E0000000000000ull,
      0x43F0000000000000ull, 0x41E0000000000000ull, 0x41F0000000000000ull, 0x7FE0000000000000ull,
      0x7FEFFFFFFFFFFFFFull, 0x7FF0000000000000ull, 0x7FF8000000000000ull, 0x7FF8000000000123ull,
      0x7FF0000000000001ull, 0x7FF4000000000000ull, 0x47EFFFFFE0000000ull, 0x380FFFFFFFFFFFFFull};
  std::vector<uint64_t> v;
  for (uint64_t m : kMagnitudes) {
    v.push_back(m);
    v.push_back(m | kSign);
  }
  return v;
}

// Runs fully pipelined units fed the same operands: drive(t) sets the
// operands of cycle t, check(i, k) reads unit i's result of operands k
// latencies[i] clock edges after they were set.
template <class Model, class Drive, class Check>
void run_pipelined_multi(Clocked<Model>& sim, size_t n, const std::vector<size_t>& latencies,
                         Drive drive, Check check) {
  size_t longest = 0;
  for (size_t l : latencies) longest = std::max(longest, l);
  for (size_t t = 0; t + 1 < n + longest; ++t) {
    if (t < n) drive(t);
    sim.tick();
    for (size_t i = 0; i < latencies.size(); ++i)
      if (t + 1 >= latencies[i] && t + 1 - latencies[i] < n) check(i, t + 1 - latencies[i]);
  }
}

// One fully pipelined unit: check(k) reads the result of operands k.
template <class Model, class Drive, class Check>
void run_pipelined(Clocked<Model>& sim, size_t n, size_t latency, Drive drive, Check check) {
  run_pipelined_multi(sim, n, {latency}, drive, [&](size_t, size_t k) { check(k); });
}

}  // namespace fp64test
