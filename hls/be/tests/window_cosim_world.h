// The figures' world of the window co-simulation tests (horizon 20, up to
// 200 features, track age 10, golden's simulated stereo world after 23
// keyframes: the window full) and the comparisons of their outputs by bit
// pattern.
#pragma once

#include <cstdio>
#include <cstring>
#include <memory>

#include "backend_cosim_world.h"

namespace navion::test {

struct Full {
  std::unique_ptr<Harness> h;
  std::unique_ptr<be_window> w;
};

inline Full& full() {
  static Full* s = [] {
    auto* p = new Full;
    p->h = std::make_unique<Harness>(true, 21u, 200, 10);
    for (int k = 1; k <= 22; ++k) p->h->step(p->h->next_input());
    p->w = std::make_unique<be_window>();
    std::memset(static_cast<void*>(p->w.get()), 0, sizeof(be_window));
    p->h->window(*p->w);
    return p;
  }();
  return *s;
}

inline int diff_system(const char* name, const be_system& c, const be_system& r, int n) {
  int bad =
      diff_doubles(name, c.h, r.h, be_system::layout::kSize) + diff_doubles(name, c.e, r.e, 15 * n);
  for (int k = 0; k < n; ++k) bad += c.touched[k] != r.touched[k];
  return bad;
}

inline int diff_tracks(const be_track_store& c, const be_track_store& r) {
  int bad = 0;
  for (int k = 0; k < be_track_store::kEntries; ++k) bad += !(c.sparse[k] == r.sparse[k]);
  for (int k = 0; k < be_track_store::kDenseWords; ++k) {
    for (int a = 0; a < 3; ++a) bad += c.z[k][a] != r.z[k][a];
    bad += !(c.obs_kf[k] == r.obs_kf[k]);
    bad += !(c.right[k] == r.right[k]);
    bad += !(c.free_list[k] == r.free_list[k]);
  }
  bad += c.free_count != r.free_count;
  if (bad) std::printf("  track memory: %d words differ\n", bad);
  return bad;
}

inline void nan_system(be_system& s, std::uint64_t tag) {
  fill_nan(s.h, be_system::layout::kSize, tag);
  fill_nan(s.e, 300, tag + 1);
}

}  // namespace navion::test
