// A second source defining k: rtl_gen names both sources.
int k(int a, int b) { return a + b; }
