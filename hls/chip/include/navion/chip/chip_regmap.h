// The chip's register map (chip_registers.def) as compile-time constants:
// one reg_info per register (name, address, access, format, reset, range,
// source field, description), the index and address of every register by
// name (reg::FT_LEVELS, addr::FT_LEVELS), and the integer tables the
// config-port kernel reads as ROMs: reset words, range keys, attributes and
// the address decoder. The table is checked here at compile time (unique
// names and addresses inside their block, widths, exact ranges, resets in
// range), so a bad row does not build.
//
// Words on the 32-bit config port: UINT zero-extended, SINT/SFIX
// sign-extended (two's complement of 32 bits), UFIX/SFIX the raw fixed-point
// integer, F32 the IEEE binary32 bits. A write is in range when its order
// key (order_key) lies between the keys of MIN and MAX, so one unsigned
// comparison pair checks every kind; for F32 this also rejects NaN and
// -0.0 where MIN is 0 (the encoder writes +0.0).
#pragma once

#include <array>
#include <bit>
#include <cstdint>

namespace navion::chip {

enum class reg_access : std::uint8_t { kRW, kRO, kW1C, kWO };
enum class reg_kind : std::uint8_t { kUINT, kSINT, kUFIX, kSFIX, kF32 };
enum class reg_block : std::uint8_t {
#define NAVION_REG_BLOCK(BLOCK, BASE, TITLE) BLOCK,
#include "navion/chip/chip_registers.def"
};

// Response of one config-port access; an error sets bit (response - 1) of
// ERR_STATUS.
enum cfg_response : int {
  kCfgOk = 0,
  kCfgUnknownWrite = 1,  // write to an address without a register
  kCfgOutOfRange = 2,    // write of a value outside the register's range
  kCfgReadOnly = 3,      // write to a RO register
  kCfgUnknownRead = 4,   // read of an address without a register
};

inline constexpr int kAddrBits = 9;
inline constexpr std::uint32_t kAddrWords = 1u << kAddrBits;

struct block_info {
  reg_block block;
  const char* id;
  std::uint32_t base;
  const char* title;
};

struct reg_info {
  reg_block block;
  const char* name;
  std::uint32_t addr;
  reg_access access;
  reg_kind kind;
  int width;  // bits the register holds
  int ibits;  // UFIX/SFIX: integer bits (navion::fixed<width, ibits>)
  double reset, min, max;
  const char* field;  // configuration field, "" for the chip's own registers
  const char* desc;
};

struct host_field_info {
  const char* field;
  const char* why;
};

inline constexpr block_info kBlocks[] = {
#define NAVION_REG_BLOCK(BLOCK, BASE, TITLE) {reg_block::BLOCK, #BLOCK, BASE, TITLE},
#include "navion/chip/chip_registers.def"
};

inline constexpr reg_info kRegs[] = {
#define NAVION_REG(BLOCK, NAME, ADDR, ACCESS, KIND, WIDTH, IBITS, RESET, MIN, MAX, FIELD, DESC) \
  {reg_block::BLOCK,                                                                            \
   #NAME,                                                                                       \
   ADDR,                                                                                        \
   reg_access::k##ACCESS,                                                                       \
   reg_kind::k##KIND,                                                                           \
   WIDTH,                                                                                       \
   IBITS,                                                                                       \
   static_cast<double>(RESET),                                                                  \
   static_cast<double>(MIN),                                                                    \
   static_cast<double>(MAX),                                                                    \
   FIELD,                                                                                       \
   DESC},
#include "navion/chip/chip_registers.def"
};

inline constexpr host_field_info kHostFields[] = {
#define NAVION_HOST_FIELD(FIELD, WHY) {FIELD, WHY},
#include "navion/chip/chip_registers.def"
};

inline constexpr int kRegCount = static_cast<int>(sizeof(kRegs) / sizeof(kRegs[0]));
inline constexpr int kBlockCount = static_cast<int>(sizeof(kBlocks) / sizeof(kBlocks[0]));

// reg::NAME: the register's index in kRegs; addr::NAME: its word address.
namespace reg {
enum index : int {
#define NAVION_REG(BLOCK, NAME, ...) NAME,
#include "navion/chip/chip_registers.def"
};
}  // namespace reg

namespace addr {
#define NAVION_REG(BLOCK, NAME, ADDR, ...) inline constexpr std::uint32_t NAME = ADDR;
#include "navion/chip/chip_registers.def"
}  // namespace addr

// ---- Encoding of values (host and compile time) ---------------------------

// Fraction bits of a register (0 for integers and F32).
constexpr int frac_bits(const reg_info& r) {
  return r.kind == reg_kind::kUFIX || r.kind == reg_kind::kSFIX ? r.width - r.ibits : 0;
}

constexpr double pow2(int e) {
  double p = 1.0;
  for (int i = 0; i < e; ++i) p *= 2.0;
  for (int i = 0; i > e; --i) p *= 0.5;
  return p;
}

// Nearest integer, halves away from zero (|x| < 2^52).
constexpr std::int64_t round_half_away(double x) {
  const double a = x < 0 ? -x : x;
  auto t = static_cast<std::int64_t>(a);
  if (a - static_cast<double>(t) >= 0.5) ++t;
  return x < 0 ? -t : t;
}

// The signed integer a value of a UINT/SINT/UFIX/SFIX register rounds to
// (raw units), or the F32 bits; no range check.
constexpr std::int64_t to_raw_integer(const reg_info& r, double v) {
  return round_half_away(v * pow2(frac_bits(r)));
}

// The port word of value v (already known to be in range): integers and
// fixed point rounded to nearest (halves away from zero), F32 rounded to
// nearest even, -0.0 written as +0.0.
constexpr std::uint32_t encode_word(const reg_info& r, double v) {
  if (r.kind == reg_kind::kF32) {
    const float f = static_cast<float>(v);
    return f == 0.0f ? 0u : std::bit_cast<std::uint32_t>(f);
  }
  return static_cast<std::uint32_t>(to_raw_integer(r, v));
}

// The value a port word stands for.
constexpr double decode_word(const reg_info& r, std::uint32_t w) {
  switch (r.kind) {
    case reg_kind::kF32:
      return static_cast<double>(std::bit_cast<float>(w));
    case reg_kind::kSINT:
    case reg_kind::kSFIX:
      return static_cast<double>(static_cast<std::int32_t>(w)) * pow2(-frac_bits(r));
    default:
      return static_cast<double>(w) * pow2(-frac_bits(r));
  }
}

// Quantization step of a register's value: 2^-frac for integers and fixed
// point; for F32 the spacing of binary32 at |v| (2^(e - 23)).
constexpr double quantization_step(const reg_info& r, double v) {
  if (r.kind != reg_kind::kF32) return pow2(-frac_bits(r));
  double a = v < 0 ? -v : v;
  if (a < 1.1754943508222875e-38) return pow2(-149);
  int e = 0;
  while (a >= 2.0) a *= 0.5, ++e;
  while (a < 1.0) a *= 2.0, --e;
  return pow2(e - 23);
}

// Key kinds of the range check: how a port word is mapped to an unsigned
// key that orders as the values do.
enum key_kind : std::uint8_t { kKeyUnsigned = 0, kKeySigned = 1, kKeyFloat = 2 };

constexpr key_kind key_kind_of(reg_kind k) {
  if (k == reg_kind::kSINT || k == reg_kind::kSFIX) return kKeySigned;
  if (k == reg_kind::kF32) return kKeyFloat;
  return kKeyUnsigned;
}

// Unsigned: the word; signed: offset binary (sign bit flipped); binary32:
// sign-magnitude turned into offset binary (negatives complemented), so
// -inf < ... < -0 < +0 < ... < +inf, NaNs beyond the infinities.
constexpr std::uint32_t order_key(int kind, std::uint32_t w) {
  if (kind == kKeySigned) return w ^ 0x80000000u;
  if (kind == kKeyFloat) return (w & 0x80000000u) != 0 ? ~w : (w | 0x80000000u);
  return w;
}

// ---- The tables the kernel reads -------------------------------------------

namespace detail {

constexpr bool str_eq(const char* a, const char* b) {
  while (*a != 0 && *a == *b) ++a, ++b;
  return *a == *b;
}

constexpr std::uint32_t fnv1a(std::uint32_t h, std::uint32_t word) {
  for (int i = 0; i < 4; ++i) h = (h ^ ((word >> (8 * i)) & 0xFFu)) * 16777619u;
  return h;
}

constexpr std::uint32_t fnv1a(std::uint32_t h, const char* s) {
  for (; *s != 0; ++s) h = (h ^ static_cast<unsigned char>(*s)) * 16777619u;
  return fnv1a(h, 0u);
}

// Whether a value is an exact port word of the register (for MIN and MAX;
// F32 bounds are rounded to binary32).
constexpr bool exact(const reg_info& r, double v) {
  if (r.kind == reg_kind::kF32) return true;
  const double s = v * pow2(frac_bits(r));
  return static_cast<double>(round_half_away(s)) == s;
}

constexpr std::int64_t span_min(const reg_info& r) {
  return r.kind == reg_kind::kSINT || r.kind == reg_kind::kSFIX
             ? -(std::int64_t{1} << (r.width - 1))
             : 0;
}
constexpr std::int64_t span_max(const reg_info& r) {
  return r.kind == reg_kind::kSINT || r.kind == reg_kind::kSFIX
             ? (std::int64_t{1} << (r.width - 1)) - 1
             : (std::int64_t{1} << r.width) - 1;
}

// One register row: format, range and reset consistent.
constexpr bool row_ok(const reg_info& r) {
  if (r.width < 1 || r.width > 32) return false;
  if (r.kind == reg_kind::kF32) {
    if (r.width != 32 || r.ibits != 0) return false;
  } else if (r.kind == reg_kind::kUINT || r.kind == reg_kind::kSINT) {
    if (r.ibits != r.width) return false;
  } else if (r.ibits < 0 || r.ibits > r.width) {
    return false;
  }
  if (!exact(r, r.min) || !exact(r, r.max) || !(r.min <= r.max)) return false;
  if (r.kind != reg_kind::kF32) {
    const std::int64_t lo = to_raw_integer(r, r.min), hi = to_raw_integer(r, r.max);
    if (lo < span_min(r) || hi > span_max(r)) return false;
    const std::int64_t rs = to_raw_integer(r, r.reset);
    if (r.kind == reg_kind::kUINT || r.kind == reg_kind::kSINT) {
      if (static_cast<double>(rs) != r.reset) return false;  // integer resets are exact
    }
    return rs >= lo && rs <= hi;
  }
  const float f = static_cast<float>(r.reset);
  return f >= static_cast<float>(r.min) && f <= static_cast<float>(r.max);
}

// Names unique, addresses unique, inside the address space, inside their
// block (at or after its base, before the next block's) and increasing.
constexpr bool table_ok() {
  for (int b = 1; b < kBlockCount; ++b)
    if (kBlocks[b].base <= kBlocks[b - 1].base) return false;
  for (int i = 0; i < kRegCount; ++i) {
    const reg_info& r = kRegs[i];
    if (!row_ok(r)) return false;
    if (r.addr >= kAddrWords) return false;
    if (i > 0 && r.addr <= kRegs[i - 1].addr) return false;
    const int b = static_cast<int>(r.block);
    if (r.addr < kBlocks[b].base) return false;
    if (b + 1 < kBlockCount && r.addr >= kBlocks[b + 1].base) return false;
    for (int j = 0; j < i; ++j)
      if (str_eq(kRegs[j].name, r.name)) return false;
  }
  return true;
}

// The first bad row (kRegCount when every row is good): named in the
// static_assert below by the compiler's note on the failing index.
constexpr int first_bad_row() {
  for (int i = 0; i < kRegCount; ++i)
    if (!row_ok(kRegs[i])) return i;
  return kRegCount;
}

constexpr std::uint32_t table_hash() {
  std::uint32_t h = 2166136261u;
  for (int i = 0; i < kRegCount; ++i) {
    const reg_info& r = kRegs[i];
    h = fnv1a(h, r.name);
    h = fnv1a(h, r.field);
    h = fnv1a(h, r.addr);
    h = fnv1a(h, (static_cast<std::uint32_t>(r.access) << 24) |
                     (static_cast<std::uint32_t>(r.kind) << 16) |
                     (static_cast<std::uint32_t>(r.width) << 8) |
                     static_cast<std::uint32_t>(r.ibits));
    h = fnv1a(h, i == reg::REGMAP_HASH ? 0u : encode_word(r, r.reset));
    h = fnv1a(h, encode_word(r, r.min));
    h = fnv1a(h, encode_word(r, r.max));
  }
  return h;
}

}  // namespace detail

static_assert(detail::first_bad_row() == kRegCount, "chip_registers.def: a row is inconsistent");
static_assert(detail::table_ok(), "chip_registers.def: names, addresses or blocks inconsistent");
static_assert(kRegCount < 0xFF, "kAddrIndex holds index + 1 in 8 bits");

inline constexpr std::uint32_t kRegmapHash = detail::table_hash();

// Bits the registers hold, summed over the map.
inline constexpr int kRegBits = [] {
  int s = 0;
  for (const reg_info& r : kRegs) s += r.width;
  return s;
}();

// Port words: reset value of every register (REGMAP_HASH holds kRegmapHash).
inline constexpr std::array<std::uint32_t, kRegCount> kRegReset = [] {
  std::array<std::uint32_t, kRegCount> a{};
  for (int i = 0; i < kRegCount; ++i)
    a[i] = i == reg::REGMAP_HASH ? kRegmapHash : encode_word(kRegs[i], kRegs[i].reset);
  return a;
}();

// Range keys of MIN and MAX.
inline constexpr std::array<std::uint32_t, kRegCount> kRegMinKey = [] {
  std::array<std::uint32_t, kRegCount> a{};
  for (int i = 0; i < kRegCount; ++i)
    a[i] = order_key(key_kind_of(kRegs[i].kind), encode_word(kRegs[i], kRegs[i].min));
  return a;
}();
inline constexpr std::array<std::uint32_t, kRegCount> kRegMaxKey = [] {
  std::array<std::uint32_t, kRegCount> a{};
  for (int i = 0; i < kRegCount; ++i)
    a[i] = order_key(key_kind_of(kRegs[i].kind), encode_word(kRegs[i], kRegs[i].max));
  return a;
}();

// Attributes: bits 1:0 the access (reg_access), bits 3:2 the key kind.
inline constexpr std::array<std::uint8_t, kRegCount> kRegAttr = [] {
  std::array<std::uint8_t, kRegCount> a{};
  for (int i = 0; i < kRegCount; ++i)
    a[i] = static_cast<std::uint8_t>(static_cast<int>(kRegs[i].access) |
                                     (static_cast<int>(key_kind_of(kRegs[i].kind)) << 2));
  return a;
}();

// Address decoder: index + 1 of the register at each word address, 0 where
// there is none.
inline constexpr std::array<std::uint8_t, kAddrWords> kAddrIndex = [] {
  std::array<std::uint8_t, kAddrWords> a{};
  for (int i = 0; i < kRegCount; ++i) a[kRegs[i].addr] = static_cast<std::uint8_t>(i + 1);
  return a;
}();

// The register at an address, or -1.
constexpr int index_of_address(std::uint32_t a) {
  return a < kAddrWords ? static_cast<int>(kAddrIndex[a]) - 1 : -1;
}

// Whether a port word lies in the register's range.
constexpr bool in_range(int index, std::uint32_t w) {
  const std::uint32_t k = order_key(kRegAttr[index] >> 2, w);
  return k >= kRegMinKey[index] && k <= kRegMaxKey[index];
}

}  // namespace navion::chip
