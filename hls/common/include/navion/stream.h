// navion::stream<T, Depth>: a first-in first-out channel between the
// processes of a dataflow region (NAVION_DATAFLOW, navion/hls_pragmas.h).
//
//   void produce(const uint8_t in[N], navion::stream<uint16_t, 4>& out);
//   void consume(navion::stream<uint16_t, 4>& in, uint32_t out[N]);
//   void top(const uint8_t in[N], uint32_t out[N]) {
//     NAVION_DATAFLOW;
//     navion::stream<uint16_t, 4> s;
//     produce(in, s);
//     consume(s, out);
//   }
//
// C simulation runs the processes one after another in program order, so a
// stream is an unbounded queue there: write() appends, read() takes the
// oldest element and throws navion::stream_error when there is none (a read
// past the end, which would block the hardware forever). rtl_gen makes a
// stream a FIFO of Depth words of sizeof(T) * 8 bits with valid/ready on
// both sides (rtl_gen/lib/navion_fifo.v); read() and write() block while the
// FIFO is empty or full, and the processes run concurrently. The bits are
// the same either way; a Depth too small for the order in which the
// processes produce and consume is a deadlock that co-simulation reports.
//
// T is trivially copyable and at most 64 bits wide (ac_fixed-like types,
// integers, small packed structs).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>

#if !defined(NAVION_SYNTHESIS)
#include <deque>
#include <stdexcept>
#include <string>
#endif

namespace navion {

#if defined(NAVION_SYNTHESIS) && defined(__clang__)
extern "C" {
// rtl_gen's stream operators: the stream object, its element bits and depth.
void navion_stream_declare(const volatile void* stream, unsigned bits, unsigned depth);
unsigned long long navion_stream_read(const volatile void* stream, unsigned bits);
void navion_stream_write(const volatile void* stream, unsigned long long value, unsigned bits);
}
#else
// A read of an empty stream in C simulation.
class stream_error : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};
#endif

template <typename T, int Depth = 2>
class stream {
  static_assert(Depth >= 1, "navion::stream: the depth must be at least 1");
  static_assert(Depth <= 65536,
                "navion::stream: a depth above 65536 words is a memory, not a FIFO");
  static_assert(std::is_trivially_copyable_v<T>, "navion::stream: T must be trivially copyable");
  static_assert(sizeof(T) <= 8, "navion::stream: T must be at most 64 bits wide");

 public:
  using value_type = T;
  static constexpr int depth = Depth;
  static constexpr unsigned bits = unsigned(sizeof(T) * 8);

#if defined(NAVION_SYNTHESIS) && defined(__clang__)
  __attribute__((always_inline)) explicit stream(const char* name = nullptr) {
    (void)name;
    navion_stream_declare(this, bits, unsigned(Depth));
  }
  __attribute__((always_inline)) T read() {
    unsigned long long raw = navion_stream_read(this, bits);
    T v;
    std::memcpy(&v, &raw, sizeof(T));
    return v;
  }
  __attribute__((always_inline)) void write(const T& v) {
    unsigned long long raw = 0;
    std::memcpy(&raw, &v, sizeof(T));
    navion_stream_write(this, raw, bits);
  }
#else
  explicit stream(const char* name = "stream") : name_(name) {}
  stream(const stream&) = delete;
  stream& operator=(const stream&) = delete;

  T read() {
    if (q_.empty())
      throw stream_error(std::string("navion::stream '") + name_ + "': read of an empty stream (" +
                         std::to_string(reads_) + " elements read so far)");
    T v = q_.front();
    q_.pop_front();
    ++reads_;
    return v;
  }
  void write(const T& v) { q_.push_back(v); }

  // C simulation and testbench only.
  bool empty() const { return q_.empty(); }
  const T& front() const { return q_.front(); }
  std::size_t size() const { return q_.size(); }
  const char* name() const { return name_; }

 private:
  const char* name_;
  std::deque<T> q_;
  std::size_t reads_ = 0;
#endif
};

}  // namespace navion
