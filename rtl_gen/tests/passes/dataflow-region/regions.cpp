#include <cstdint>

#include "navion/hls_pragmas.h"
#include "navion/stream.h"

using S = navion::stream<int16_t, 2>;

static void src(const int16_t in[32], S& s) {
  for (int i = 0; i < 32; ++i) s.write(in[i]);
}
static void src16(const int16_t in[16], S& s) {
  for (int i = 0; i < 16; ++i) s.write(in[i]);
}
static void sink(S& s, int16_t out[32]) {
  for (int i = 0; i < 32; ++i) out[i] = s.read();
}
static void sink8(S& s, int16_t out[8]) {
  for (int i = 0; i < 8; ++i) out[i] = s.read();
}

// Two processes and the FIFO between them.
void region_ok(const int16_t in[32], int16_t out[32]) {
  NAVION_DATAFLOW;
  S s("s");
  src(in, s);
  sink(s, out);
}

// The reader takes 32 of the writer's 16.
void region_short(const int16_t in[16], int16_t out[32]) {
  NAVION_DATAFLOW;
  S s("s");
  src16(in, s);
  sink(s, out);
}

// 24 of 32 left over in a FIFO of 2.
void region_left_over(const int16_t in[32], int16_t out[8]) {
  NAVION_DATAFLOW;
  S s("s");
  src(in, s);
  sink8(s, out);
}

// Two readers of one stream.
void region_two_readers(const int16_t in[32], int16_t a[32], int16_t b[32]) {
  NAVION_DATAFLOW;
  S s("s");
  src(in, s);
  sink(s, a);
  sink(s, b);
}

// One array parameter given to two processes.
void region_shared_param(int16_t in[32], int16_t out[32]) {
  NAVION_DATAFLOW;
  S s("s"), t("t");
  src(in, s);
  src(in, t);
  sink(s, out);
  sink(t, out);
}

// A stream nobody writes.
void region_no_writer(int16_t out[32]) {
  NAVION_DATAFLOW;
  S s("s");
  sink(s, out);
}

NAVION_NO_INLINE static void take16(const int16_t in[16], int16_t out[16]) {
  for (int i = 0; i < 16; ++i) out[i] = in[i];
}

// A sub-module call handed a pointer into the middle of an array.
void call_middle(const int16_t in[32], int16_t out[16]) { take16(in + 8, out); }
