#pragma once
#include <cstdint>
// A pointer advanced in a loop and used after it (indvars' exit value is a
// byte offset whose low bits are known zero).
uint32_t pointer_walk_exit(uint32_t e, uint32_t v);
