#pragma once
#include <cstdint>
// Loop flattening (NAVION_FLATTEN, rtl_gen/src/loop_flatten.h) over small
// images of kFlatCols columns and a run-time number of rows.
constexpr int kFlatCols = 16;

// out (kFlatCols x rows) = transpose of in (rows x kFlatCols), each pixel
// offset by r - c; returns a checksum carried through both loops. The nest
// is flattened and pipelined at II 1 (the pipeline request on the outer loop).
int32_t flat_transpose(const int16_t* in, int16_t* out, int rows);

// The same nest without flattening: the inner loop pipelined, drained and
// refilled at every row (the figure flattening is compared with).
int32_t flat_transpose_nested(const int16_t* in, int16_t* out, int rows);

// A causal 1x3 box filter along each row, its window cleared at every row;
// the pipeline request on the inner loop applies to the flattened loop.
uint32_t flat_box(const uint8_t* in, uint16_t* out, int rows);

// Two nests marked NAVION_FLATTEN that are not perfect (a store between the
// loops; a run-time inner bound): left as they are, results exact.
int32_t flat_rejects(const int16_t* in, int32_t* row_sums, int rows, int cols);

// Vertical differences of rows r + 1 and r (in has rows + 1 rows): the outer
// counter's increment is computed before the inner loop and shared with the
// next row's base; the flattened loop must advance it every row.
int32_t flat_next_row(const int16_t* in, int16_t* out, int rows);
