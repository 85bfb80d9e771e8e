#pragma once
#include <cstdint>
// std::exit from an inlined helper and std::quick_exit after a pipelined
// search (a C++ kernel): the index of the first a[i] above the threshold,
// out[i] = a[i] - threshold up to it. A negative threshold exits with
// status 3 before the search, finding nothing exits with the status n (so
// the status is a run-time value), a found value equal to 0x7fff quick-exits
// with 9 after out is written.
int exit_search(const int32_t* a, int n, int32_t threshold, int32_t* out);
