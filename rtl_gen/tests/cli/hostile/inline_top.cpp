// An inline top (linkonce_odr), called by another function.
inline int k(int a, int b) { return a * b + 1; }
int caller(int x) { return k(x, 2); }
