#include "adpcm_codec.h"

namespace {

const int8_t kIndexTable[16] = {-1, -1, -1, -1, 2, 4, 6, 8, -1, -1, -1, -1, 2, 4, 6, 8};

const int16_t kStepTable[89] = {
    7,     8,     9,     10,    11,    12,    13,    14,    16,    17,    19,   21,    23,
    25,    28,    31,    34,    37,    41,    45,    50,    55,    60,    66,   73,    80,
    88,    97,    107,   118,   130,   143,   157,   173,   190,   209,   230,  253,   279,
    307,   337,   371,   408,   449,   494,   544,   598,   658,   724,   796,  876,   963,
    1060,  1166,  1282,  1411,  1552,  1707,  1878,  2066,  2272,  2499,  2749, 3024,  3327,
    3660,  4026,  4428,  4871,  5358,  5894,  6484,  7132,  7845,  8630,  9493, 10442, 11487,
    12635, 13899, 15289, 16818, 18500, 20350, 22385, 24623, 27086, 29794, 32767};

struct State {
  int32_t predicted;
  int32_t index;
};

int32_t clamp16(int32_t v) { return v > 32767 ? 32767 : v < -32768 ? -32768 : v; }

int32_t clamp_index(int32_t i) { return i < 0 ? 0 : i > 88 ? 88 : i; }

int32_t reconstruct(int32_t step, uint8_t code) {
  int32_t diff = step >> 3;
  if (code & 4) diff += step;
  if (code & 2) diff += step >> 1;
  if (code & 1) diff += step >> 2;
  return (code & 8) ? -diff : diff;
}

uint8_t encode_sample(State& s, int16_t sample) {
  int32_t step = kStepTable[s.index];
  int32_t diff = int32_t(sample) - s.predicted;
  uint8_t code = 0;
  if (diff < 0) {
    code = 8;
    diff = -diff;
  }
  int32_t mask = 4;
  for (int bit = 0; bit < 3; ++bit) {
    if (diff >= step) {
      code |= uint8_t(mask);
      diff -= step;
    }
    step >>= 1;
    mask >>= 1;
  }
  s.predicted = clamp16(s.predicted + reconstruct(kStepTable[s.index], code));
  s.index = clamp_index(s.index + kIndexTable[code]);
  return code;
}

int16_t decode_sample(State& s, uint8_t code) {
  s.predicted = clamp16(s.predicted + reconstruct(kStepTable[s.index], code));
  s.index = clamp_index(s.index + kIndexTable[code]);
  return int16_t(s.predicted);
}

void encode(const int16_t* pcm, uint8_t* codes, int n) {
  State s{0, 0};
  for (int i = 0; i < n; ++i) {
    uint8_t c = encode_sample(s, pcm[i]);
    if (i & 1)
      codes[i >> 1] = uint8_t(codes[i >> 1] | (c << 4));
    else
      codes[i >> 1] = c;
  }
}

void decode(const uint8_t* codes, int16_t* out, int n) {
  State s{0, 0};
  for (int i = 0; i < n; ++i) {
    uint8_t c = (i & 1) ? uint8_t(codes[i >> 1] >> 4) : uint8_t(codes[i >> 1] & 15);
    out[i] = decode_sample(s, c);
  }
}

}  // namespace

int32_t adpcm_codec(const int16_t* pcm, uint8_t* codes, int16_t* decoded, int n) {
  encode(pcm, codes, n);
  decode(codes, decoded, n);
  int32_t err = 0;
  for (int i = 0; i < n; ++i) {
    int32_t d = int32_t(pcm[i]) - decoded[i];
    err += d < 0 ? -d : d;
  }
  return err;
}
