#pragma once
#include <cstdint>
// A 16-bit RISC-style instruction interpreter: 8 registers, 64 words of data
// memory; runs its built-in program (the sum of i * i + (i ^ seed) for
// i < n, kept in memory, then read back) for at most 4096 instructions.
// Returns r1; *steps gets the instructions executed. A program still running
// after 4096 instructions ends the kernel with exit(2) (navion::kernel_exit).
int32_t risc(int32_t n, int32_t seed, int32_t* steps);
