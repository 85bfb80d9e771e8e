#include "huffman.h"

namespace {

// T.81 table K.3: the number of codes of each length 1-16, and the symbols.
const uint8_t kBits[16] = {0, 1, 5, 1, 1, 1, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0};
const uint8_t kValues[12] = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};

struct Tables {
  uint16_t code[12];  // EHUFCO by symbol
  uint8_t size[12];   // EHUFSI by symbol
  int32_t mincode[17], maxcode[17], valptr[17];
};

// T.81 C.1-C.3 (code sizes and codes) and F.2.2.3 (decoder tables).
void build(Tables& t) {
  uint16_t code = 0;
  int32_t k = 0;
  for (int len = 1; len <= 16; ++len) {
    t.valptr[len] = k;
    t.mincode[len] = code;
    for (int i = 0; i < kBits[len - 1]; ++i) {
      t.code[kValues[k]] = code;
      t.size[kValues[k]] = uint8_t(len);
      ++code;
      ++k;
    }
    t.maxcode[len] = kBits[len - 1] ? code - 1 : -1;
    code = uint16_t(code << 1);
  }
}

}  // namespace

int32_t huffman(const uint8_t* symbols, int32_t n, uint32_t* words, int32_t* bits) {
  Tables t;
  build(t);
  if (n > 200) n = 200;  // 200 symbols of at most 9 bits fit 64 words
  int32_t at = 0;
  for (int32_t i = 0; i < 64; ++i) words[i] = 0;
  for (int32_t i = 0; i < n; ++i) {
    const uint8_t s = symbols[i] % 12;
    for (int b = t.size[s] - 1; b >= 0; --b, ++at)
      if ((t.code[s] >> b) & 1) words[at >> 5] |= 1u << (31 - (at & 31));
  }
  *bits = at;
  int32_t bad = 0, pos = 0;
  for (int32_t i = 0; i < n; ++i) {
    int32_t code = 0, len = 0;
    do {
      code = code << 1 | int32_t((words[pos >> 5] >> (31 - (pos & 31))) & 1);
      ++pos;
      ++len;
    } while (len < 16 && code > t.maxcode[len]);
    const int32_t value = kValues[t.valptr[len] + code - t.mincode[len]];
    bad += value != symbols[i] % 12;
  }
  return bad;
}
