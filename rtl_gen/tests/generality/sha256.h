/* SHA-256 (FIPS 180-4) of a message of up to 119 bytes. */
#pragma once
#include <stdint.h>
/* Hashes msg[0..len) into digest[8]; returns 0 when the built-in check
   (SHA-256("abc")) holds, 1 otherwise. */
int32_t sha256(const uint8_t* msg, int32_t len, uint32_t digest[8]);
