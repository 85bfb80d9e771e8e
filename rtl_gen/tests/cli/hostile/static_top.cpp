// A static top called by another function: kept, not deleted as dead.
static int k(int a, int b) { return a * b + 1; }
int caller(int x) { return k(x, 2); }
