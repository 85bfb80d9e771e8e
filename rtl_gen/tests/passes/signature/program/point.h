/* A type of the top's signature, reached only through program_types.h. */
#pragma once
struct point {
  int x, y;
};
