#include "switch_case.h"

int32_t switch_case(const uint8_t* ops, const int32_t* args, int n) {
  int32_t acc = 1;
  for (int i = 0; i < n; ++i) {
    int32_t v = args[i];
    switch (ops[i] % 9) {
      case 0:
        acc += v;
        break;
      case 1:
        acc -= v;
        break;
      case 2:
        acc *= (v | 1);
        break;
      case 3:
        acc ^= v << 3;
        break;
      case 5:
        acc = acc > v ? acc : v;
        break;
      case 6:
      case 7:
        acc = (acc >> 2) + v;
        break;
      default:
        acc = ~acc;
        break;
    }
  }
  return acc;
}
