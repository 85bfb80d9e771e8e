// Recursion cannot become hardware: rtl_gen must reject it with the line of the recursive call.
int depth(int n) { return n <= 0 ? 0 : 1 + depth(n / 2); }

int bad_recursion(int n) { return depth(n); }
