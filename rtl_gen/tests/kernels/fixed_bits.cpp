#include "fixed_bits.h"

void fixed_bits(const word16* w, const q4_12* x, word16* swapped, q4_12* mant, exp5* expo,
                bool* full, q4_12w* widened, int n) {
  for (int i = 0; i < n; ++i) {
    word16 v = w[i];
    word16 s{};
    s.set_range<15, 8>(v.range<7, 0>());  // byte swap through both range forms
    s.range<7, 0>() = v.range<15, 8>();
    swapped[i] = s;
    q4_12 m = x[i];
    exp5 e = expo[i];
    full[i] = m.normalize(e);
    mant[i] = m;
    expo[i] = e;
    widened[i] = x[i].shiftl<4>() + x[i].shiftr<6>();
  }
}
