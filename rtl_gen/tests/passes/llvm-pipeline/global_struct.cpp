// A static struct of arrays of three widths with a nested struct, copied
// whole into a port: one global per field after llvm-pipeline.
#include <cstdint>

struct inner {
  uint16_t hist[8];
  int64_t total;
};

struct state {
  int32_t words[16];
  uint8_t bytes[16];
  inner in;
  bool primed;
};

static state g;

void global_struct(const uint8_t x[16], inner* out) {
  for (int i = 0; i < 16; ++i) {
    g.bytes[i] = static_cast<uint8_t>(g.bytes[i] + x[i]);
    g.words[i] += g.bytes[i];
    g.in.hist[x[i] & 7] += 1;
    g.in.total += g.words[i];
  }
  g.primed = true;
  *out = g.in;
}

// The same struct read byte by byte at a run-time offset: it stays one object.
static state h;

uint8_t global_struct_bytes(int k) {
  h.words[3] = k;
  return reinterpret_cast<const uint8_t*>(&h)[k];
}
