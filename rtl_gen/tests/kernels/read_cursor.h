#pragma once
#include <cstdint>
// A static pointer variable used as a read cursor into a buffer.
uint32_t read_cursor(const uint8_t* in, uint32_t n);
