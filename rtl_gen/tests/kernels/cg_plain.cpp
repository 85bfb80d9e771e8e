#include "cg_kernels.h"

#include "cg_blocks.h"

uint32_t cg_plain(int op, const int32_t in[kCgN], int32_t out[kCgN], double* e) {
  return cg::run(op, in, out, e);
}
