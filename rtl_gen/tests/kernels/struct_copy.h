#pragma once
#include <cstdint>
// A struct of double and int arrays inside a struct behind a pointer
// parameter: a local copy of one element, partial writes through a call
// (R, v, p), a copy back into the next slot (the shape of a keyframe
// prediction; bg, ba and the ints carry over).
struct CopyState {
  double R[9];
  double v[3];
  double p[3];
  double bg[3];
  double ba[3];
  int32_t id[2];
};
struct CopyWindow {
  int32_t n;
  int32_t tag;
  CopyState x[4];
};
int32_t struct_copy(CopyWindow* w, const double* dt);
