// Helpers shared by the C++ wrappers rtl_gen generates around Verilated
// models: moving host bytes in and out of ports of any width.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <type_traits>

namespace navion::rtl {

// Lets a generated declaration spell any type without declarator syntax:
// id<unsigned char const (*)[752]> is that pointer type.
template <class T>
using id = T;

template <class T>
void* address_of(T* p) {
  return const_cast<void*>(static_cast<const volatile void*>(p));
}
template <class T>
void* address_of(const T& v) {
  return const_cast<void*>(static_cast<const volatile void*>(&v));
}

// Copies `bytes` host bytes (little endian) into a port of `width` bits.
template <class Port>
void put_bits(Port& port, const void* src, std::size_t bytes, unsigned width) {
  const auto* s = static_cast<const unsigned char*>(src);
  if constexpr (std::is_integral_v<Port>) {
    std::uint64_t v = 0;
    std::memcpy(&v, s, bytes < sizeof(v) ? bytes : sizeof(v));
    if (width < 64) v &= (std::uint64_t(1) << width) - 1;
    port = static_cast<Port>(v);
  } else {
    constexpr std::size_t words = sizeof(port) / sizeof(port[0]);
    for (std::size_t w = 0; w < words; ++w) {
      std::uint32_t v = 0;
      for (std::size_t b = 0; b < 4; ++b) {
        std::size_t at = w * 4 + b;
        if (at < bytes) v |= std::uint32_t(s[at]) << (8 * b);
      }
      unsigned lo = unsigned(w * 32);
      if (width <= lo)
        v = 0;
      else if (width - lo < 32)
        v &= (std::uint32_t(1) << (width - lo)) - 1;
      port[w] = v;
    }
  }
}

// Copies a port of `width` bits into `bytes` host bytes, zero-extended.
template <class Port>
void get_bits(const Port& port, void* dst, std::size_t bytes, unsigned width) {
  auto* d = static_cast<unsigned char*>(dst);
  std::memset(d, 0, bytes);
  if constexpr (std::is_integral_v<Port>) {
    std::uint64_t v = port;
    if (width < 64) v &= (std::uint64_t(1) << width) - 1;
    std::memcpy(d, &v, bytes < sizeof(v) ? bytes : sizeof(v));
  } else {
    constexpr std::size_t words = sizeof(port) / sizeof(port[0]);
    for (std::size_t w = 0; w < words; ++w) {
      std::uint32_t v = port[w];
      unsigned lo = unsigned(w * 32);
      if (width <= lo)
        v = 0;
      else if (width - lo < 32)
        v &= (std::uint32_t(1) << (width - lo)) - 1;
      for (std::size_t b = 0; b < 4; ++b) {
        std::size_t at = w * 4 + b;
        if (at < bytes) d[at] = static_cast<unsigned char>(v >> (8 * b));
      }
    }
  }
}

// Copies the bytes of a port whose byte-enable bit is set (byte-lane banks).
template <class Port>
void get_bytes_enabled(const Port& port, void* dst, std::size_t bytes, std::uint64_t enables) {
  unsigned char tmp[64];
  get_bits(port, tmp, bytes, unsigned(bytes * 8));
  auto* d = static_cast<unsigned char*>(dst);
  for (std::size_t k = 0; k < bytes; ++k)
    if ((enables >> k) & 1) d[k] = tmp[k];
}

// A signed value of `width` bits stored in `bytes` host bytes is sign-extended
// when the host type is wider than the port (C++ returns of char, short).
inline void sign_extend(void* dst, std::size_t bytes, unsigned width) {
  auto* d = static_cast<unsigned char*>(dst);
  if (width == 0 || width >= bytes * 8) return;
  bool neg = (d[(width - 1) / 8] >> ((width - 1) % 8)) & 1;
  if (!neg) return;
  for (unsigned bit = width; bit < bytes * 8; ++bit)
    d[bit / 8] |= static_cast<unsigned char>(1u << (bit % 8));
}

std::uint64_t max_cycles();  // NAVION_RTL_MAX_CYCLES, default 2^40
[[noreturn]] void cycle_limit_exceeded(const char* top, std::uint64_t cycles);

// Processes that wait on stream handshakes and none of which can go on: a
// deadlock. The message names each process and what it waits for.
class deadlock_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
// Cycles in which every busy process waits, unchanged, before the wrapper
// calls it a deadlock (NAVION_RTL_DEADLOCK_CYCLES, default 64).
std::uint64_t deadlock_cycles();

}  // namespace navion::rtl
