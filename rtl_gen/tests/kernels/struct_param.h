#pragma once
#include <cstdint>
// One struct of bool/int/double arrays and scalars behind a pointer
// parameter (the shape of the band system: touched flags next to the
// matrix), read and written: one memory port per field.
struct MixSystem {
  bool touched[10];
  int32_t count;
  double diag[12];
  int16_t col[7];
  double scale;
  uint8_t flag;
  int64_t band[9];
};
double struct_param(MixSystem* sys, const double* in, int n);
