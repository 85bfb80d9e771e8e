#pragma once
#include <cstdint>
// A 16-point number-theoretic transform (radix-2 FFT butterflies modulo the
// prime 65537, root of unity 3^4096): x[] transformed in place into X[],
// then the inverse applied to a copy. Returns the number of elements the
// round trip did not restore (0), the transform itself in x[].
int32_t ntt(uint32_t x[16]);
