// Multiplies by 10 and 7 (two terms each as shifts and adds) and a multiply of two variables.
#include <cstdint>

int32_t mul(int32_t a, int32_t b) { return a * 10 + b * 7 + a * b; }
