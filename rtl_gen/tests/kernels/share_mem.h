// Local RAM sharing (rtl_gen's default; --no-share-memories turns it off):
// share_mem has four local arrays of 32-bit words. a[64] is live from its
// fill to its reduction; c[48] from its fill, before a's reduction, to the
// end; b[32] and d[40] each only in one arm of a branch, after a is dead.
// a, b and d never live at once and share one RAM of 64 words; c, live
// across all of them, keeps its own: 112 words instead of 184.
// share_mem_nm is the same source built with --no-share-memories.
#pragma once

#include <cstdint>

// x[0..64); writes out[0..3].
void share_mem(const uint32_t* x, int32_t mode, uint32_t out[4]);
void share_mem_nm(const uint32_t* x, int32_t mode, uint32_t out[4]);
