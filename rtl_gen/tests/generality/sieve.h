/* The sieve of Eratosthenes below 512 and the decimal digits of the primes. */
#pragma once
#include <stdint.h>
/* Counts the primes below limit (at most 512) and the sum of their decimal
   digits into *digits; returns 0 when the 97 primes below 512 are found. */
int32_t sieve(int32_t limit, int32_t* count, int32_t* digits);
