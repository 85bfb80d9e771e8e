/* A C top that includes a program's source (with its main), an include
   under a false #if, and a struct type of its signature from a header. */
#include <stdint.h>
#if 0
#include "program/missing.h"
#endif
#include "program/program.c"
#include "program/program_types.h"

int32_t program_top(const struct point* p, int32_t k) { return scale(p->x + k) - p->y; }
