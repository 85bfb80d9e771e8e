#pragma once
#include <stdint.h>
// A record scanner that ends the kernel on bad input (a C kernel): running
// sums of in[0..n) into out; a word 0xdead calls abort(), a word whose top
// nibble is 0xf calls exit((w & 0xff) - 100) (negative statuses too), a
// word 0xe0000000 | s calls _Exit(s). Returns the sum.
int32_t exit_scan(const uint32_t in[32], uint32_t out[32], uint32_t n);
