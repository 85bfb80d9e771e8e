// Kernel-like functions compiled to LLVM IR by ir_width_test: each takes and
// returns raw patterns so the widths are visible in the signatures too.
#include "navion/types/fixed.h"

using navion::fixed;
using navion::integer;

using q12 = fixed<12, 4>;
using q10 = fixed<10, 2, false>;
using q32 = fixed<64, 32>;

extern "C" {

// fixed<12,4> * fixed<12,4> is fixed<24,8>: an i24 multiply.
q12::raw_type mul12_hi(q12::raw_type a, q12::raw_type b) {
  const auto p = q12::from_raw(a) * q12::from_raw(b);
  static_assert(decltype(p)::width == 24);
  return q12(p).raw();
}
decltype(q12{} * q12{})::raw_type mul12(q12::raw_type a, q12::raw_type b) {
  return (q12::from_raw(a) * q12::from_raw(b)).raw();
}

// fixed<12,4> + fixed<10,2,false>: aligned to 8 fraction bits, 4 integer
// bits plus one: an i13 add.
decltype(q12{} + q10{})::raw_type add_mixed(q12::raw_type a, q10::raw_type b) {
  return (q12::from_raw(a) + q10::from_raw(b)).raw();
}

// 64 x 64 -> i128.
decltype(q32{} * q32{})::raw_type mul64(q32::raw_type a, q32::raw_type b) {
  return (q32::from_raw(a) * q32::from_raw(b)).raw();
}

// A multiply-accumulate with rounding and saturation into 16 bits.
fixed<16, 6>::raw_type mac_sat(const q12::raw_type* a, const q12::raw_type* b, int n) {
  fixed<16, 6, true, navion::RND, navion::SAT> acc = 0;
  for (int i = 0; i < n; ++i) acc += q12::from_raw(a[i]) * q12::from_raw(b[i]);
  return fixed<16, 6>(acc).raw();
}

}  // extern "C"
