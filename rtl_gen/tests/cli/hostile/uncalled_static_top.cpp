// A static top that nothing calls: clang emits no code for it.
static int k(int a) { return a + 1; }
