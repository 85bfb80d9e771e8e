// The clock-gate kernels (cg_blocks.h): one top built without rtl_gen
// --clock-gate, one with it.
#pragma once

#include <cstdint>

uint32_t cg_plain(int op, const int32_t in[48], int32_t out[48], double* e);
uint32_t cg_gated(int op, const int32_t in[48], int32_t out[48], double* e);
