/* CRC-32 (IEEE, reflected) and CRC-16/CCITT-FALSE, bit by bit. */
#pragma once
#include <stdint.h>
/* CRC-32 of data[0..n) in the low word, CRC-16 in the high bits of *crc16;
   returns 0 when the check values of "123456789" hold. */
int32_t crc(const uint8_t* data, int32_t n, uint32_t* crc32, uint32_t* crc16);
