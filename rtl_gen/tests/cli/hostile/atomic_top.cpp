// std::atomic: one thread in hardware, the error at the kernel's line.
#include <atomic>
std::atomic<int> c;
int k(int a) {
  c += a;
  return c.load();
}
