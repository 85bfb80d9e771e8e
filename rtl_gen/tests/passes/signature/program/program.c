/* A self-checking C program: its own main, which the wrapper must not see. */
#include "program.h"

int scale(int a) { return a * 3 + 1; }

int main(void) { return scale(2) != 7; }
