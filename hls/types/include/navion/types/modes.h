// Quantization and overflow modes, with the meaning they have in ac_fixed.
//
// When bits below the target's LSB are deleted, let qb be the most
// significant deleted bit, r the OR of the other deleted bits, s the sign of
// the value and lsb the least significant kept bit. The kept value (the
// floor) is incremented by one LSB when:
//   TRN          never                     (toward minus infinity)
//   RND          qb                        (half up)
//   TRN_ZERO     s && (qb || r)            (toward zero)
//   RND_ZERO     qb && (s || r)            (half toward zero)
//   RND_INF      qb && (!s || r)           (half away from zero)
//   RND_MIN_INF  qb && r                   (half toward minus infinity)
//   RND_CONV     qb && (lsb || r)          (half to even)
//   RND_CONV_ODD qb && (!lsb || r)         (half to odd)
// When the quantized value does not fit the target:
//   WRAP         keep the low W bits
//   SAT          clamp to the largest / smallest value
//   SAT_ZERO     give 0
//   SAT_SYM      clamp to +max / -max; for signed targets the most negative
//                value also becomes -max, so the range is symmetric
#pragma once

namespace navion {

enum q_mode { TRN, RND, TRN_ZERO, RND_ZERO, RND_INF, RND_MIN_INF, RND_CONV, RND_CONV_ODD };
enum o_mode { WRAP, SAT, SAT_ZERO, SAT_SYM };

// Special values of a type, as ac_types' set_val<AC_VAL_...>: zero, the
// smallest value the type's overflow mode lets a conversion produce (-max
// for a signed SAT_SYM type, 0 for a signed 1-bit one), the largest value,
// and one LSB.
enum special_val { VAL_0, VAL_MIN, VAL_MAX, VAL_QUANTUM };

constexpr const char* name(q_mode q) {
  constexpr const char* names[] = {"TRN",     "RND",         "TRN_ZERO", "RND_ZERO",
                                   "RND_INF", "RND_MIN_INF", "RND_CONV", "RND_CONV_ODD"};
  return names[q];
}
constexpr const char* name(o_mode o) {
  constexpr const char* names[] = {"WRAP", "SAT", "SAT_ZERO", "SAT_SYM"};
  return names[o];
}

}  // namespace navion
