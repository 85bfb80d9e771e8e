#pragma once
#include <cstdint>
// Textbook RSA with the key n = 61 * 53 = 3233, e = 17, d = 2753: every
// message below n in [first, first + count) is encrypted, decrypted and
// compared. Returns the number of failures; *digest folds the ciphertexts.
int32_t rsa(int32_t first, int32_t count, uint32_t* digest);
