/* AES-128 encryption of one block (FIPS 197). */
#pragma once
#include <stdint.h>
/* Encrypts in[16] with key[16] into out[16]; returns 0 when the FIPS 197
   appendix C.1 vector encrypts to its ciphertext. */
int32_t aes128(const uint8_t key[16], const uint8_t in[16], uint8_t out[16]);
