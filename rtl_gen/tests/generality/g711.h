/* G.711 mu-law and A-law companding of 16-bit samples. */
#pragma once
#include <stdint.h>
/* Encodes pcm[0..n) to mu-law into mu[] and A-law into a[]; returns the
   number of the 256 codes of each law that do not decode, re-encode and
   decode again to the same sample (0 when the codec is consistent). */
int32_t g711(const int16_t* pcm, int32_t n, uint8_t* mu, uint8_t* a);
