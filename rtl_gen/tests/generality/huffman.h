#pragma once
#include <cstdint>
// Baseline-JPEG Huffman coding with the standard luminance DC table (ITU
// T.81 table K.3): the n symbols (0-11) are encoded MSB first into words[],
// then decoded with the canonical MINCODE / MAXCODE / VALPTR procedure of
// T.81 F.2.2.3. Returns the number of symbols that did not decode to
// themselves; *bits gets the length of the bit stream.
int32_t huffman(const uint8_t* symbols, int32_t n, uint32_t* words, int32_t* bits);
