// Full-precision result formats of the binary operators, as ac_fixed
// defines them. F = W - I is the number of fraction bits; a format is
// (width, integer bits, signed).
//
//   a * b   W1+W2 wide, I1+I2 integer bits, signed if either is
//   a + b   aligned operands plus one bit (an unsigned operand meeting a
//           signed one gains a bit to hold its range); a - b always signed
//   a / b   W1 + max(F2, 0) + S2 wide, I1 + F2 + S2 integer bits
//   a & b   aligned operands, no growth (also | and ^)
#pragma once

#include "navion/types/raw.h"

namespace navion {

template <int W1, int I1, bool S1, int W2, int I2, bool S2>
struct result {
 private:
  static constexpr int F1 = W1 - I1, F2 = W2 - I2;
  static constexpr int Ia = detail::imax(I1 + (S2 && !S1), I2 + (S1 && !S2));
  static constexpr int Fa = detail::imax(F1, F2);

 public:
  static constexpr int mult_w = W1 + W2, mult_i = I1 + I2;
  static constexpr bool mult_s = S1 || S2;
  static constexpr int plus_w = Ia + 1 + Fa, plus_i = Ia + 1;
  static constexpr bool plus_s = S1 || S2;
  static constexpr int minus_w = Ia + 1 + Fa, minus_i = Ia + 1;
  static constexpr bool minus_s = true;
  static constexpr int div_w = W1 + detail::imax(F2, 0) + S2, div_i = I1 + F2 + S2;
  static constexpr bool div_s = S1 || S2;
  static constexpr int logic_w = Ia + Fa, logic_i = Ia;
  static constexpr bool logic_s = S1 || S2;
};

}  // namespace navion
