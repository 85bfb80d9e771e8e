#pragma once
#include <cstdint>
// Partitioned array parameters (NAVION_ARRAY_PARTITION on a parameter,
// rtl_gen/src/param_partition.h): x cyclic 4 (four reads per iteration),
// y cyclic 2 (two writes per iteration, then a data-dependent
// read-modify-write of one element), t block 4 (a reference to an array, so
// its length is known). n quads of x, 2n elements of y (at least 8).
int32_t part_param(const int16_t* x, int32_t* y, const uint8_t (&t)[16], int n);

// The same computation without the partition directives: one port per
// parameter, four reads of x per iteration.
int32_t part_param_plain(const int16_t* x, int32_t* y, const uint8_t (&t)[16], int n);
