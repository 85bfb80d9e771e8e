/* The program's own header. */
#pragma once
int scale(int a);
