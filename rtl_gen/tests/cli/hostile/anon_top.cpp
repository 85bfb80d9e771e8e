// A top in an anonymous namespace, called by another function.
namespace {
int k(int a, int b) { return a * b + 1; }
}  // namespace
int caller(int x) { return k(x, 2); }
