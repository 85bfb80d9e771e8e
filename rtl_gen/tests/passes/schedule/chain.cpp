// A chain of eight dependent 32-bit adds in one block.
#include <cstdint>

int32_t chain(int32_t a, int32_t b) {
  int32_t v = a;
  v = v + b;
  v = v ^ a;
  v = v + 3;
  v = v - b;
  v = v + a;
  v = v ^ 7;
  v = v + b;
  v = v - a;
  return v;
}
