#include "sort_search.h"

namespace {
void insertion_sort(int32_t* v, int n) {
  for (int i = 1; i < n; ++i) {
    int32_t x = v[i];
    int j = i - 1;
    while (j >= 0 && v[j] > x) {
      v[j + 1] = v[j];
      --j;
    }
    v[j + 1] = x;
  }
}
int find(const int32_t* v, int n, int32_t key) {
  int lo = 0, hi = n - 1;
  while (lo <= hi) {
    int mid = lo + (hi - lo) / 2;
    if (v[mid] == key) return mid;
    if (v[mid] < key)
      lo = mid + 1;
    else
      hi = mid - 1;
  }
  return -1;
}
}  // namespace

int32_t sort_search(int32_t* v, int n, const int32_t* keys, int32_t* pos, int m) {
  insertion_sort(v, n);
  int32_t hits = 0;
  for (int i = 0; i < m; ++i) {
    pos[i] = find(v, n, keys[i]);
    hits += pos[i] >= 0;
  }
  return hits;
}
