// A plain kernel defining k (also the second source defining it).
int k(int a, int b) { return a + b; }
