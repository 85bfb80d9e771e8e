// Division by a constant zero: undefined, an error at the line.
int k(int a) { return a / 0; }
