// The chip back end's landmark table (chip_be_landmarks.h) against a
// reference model of golden Smoother's bookkeeping (std::map by id, each
// landmark's newest max_age observations in a std::deque): 400 random
// keyframes of features (surviving ids, re-observed ids the table had
// dropped, new ids), marginalizations of the oldest keyframe and window
// resets. After every operation the table must hold exactly the model's
// landmarks, in id order, with the same totals and observations.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <deque>
#include <map>
#include <memory>
#include <random>
#include <vector>

#include "navion/chip/chip_be_landmarks.h"

namespace {

namespace kc = navion::kernels::chip;

struct Obs {
  std::uint32_t kf;
  double z[3];
  bool right;
};
struct Landmark {
  std::deque<Obs> obs;
  int total = 0;
};
using Model = std::map<std::uint32_t, Landmark>;

void expect_equal(const kc::landmark_table& t, const Model& m, int step) {
  ASSERT_EQ(t.count, static_cast<int>(m.size())) << "step " << step;
  int i = 0;
  for (const auto& [id, l] : m) {
    ASSERT_EQ(t.id[i], id) << "step " << step << " row " << i;
    EXPECT_EQ(t.total[i], l.total) << "step " << step << " id " << id;
    ASSERT_EQ(t.nobs[i], l.obs.size()) << "step " << step << " id " << id;
    for (std::size_t a = 0; a < l.obs.size(); ++a) {
      const int o = i * kc::kLmAge + static_cast<int>(a);
      EXPECT_EQ(t.obs_kf[o], l.obs[a].kf) << "step " << step << " id " << id << " obs " << a;
      EXPECT_EQ(t.right[o] != 0, l.obs[a].right) << "step " << step << " id " << id;
      for (int c = 0; c < 3; ++c) EXPECT_EQ(t.z[3 * o + c], l.obs[a].z[c]) << "step " << step;
    }
    ++i;
  }
}

TEST(ChipBeLandmarks, MatchesTheSmootherBookkeeping) {
  auto table = std::make_unique<kc::landmark_table>();
  auto f = std::make_unique<kc::be_features>();
  std::int16_t pos[navion::tops::kBeFeatures];
  kc::lm_clear(*table);
  Model model;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> coord(0.0, 700.0);
  const int max_age = 6;
  std::uint32_t next_id = 0, first = 0;
  std::vector<std::uint32_t> tracked;  // the front end's live ids
  for (std::uint32_t kf = 0; kf < 400; ++kf) {
    // The front end: keep most tracks, add new ids, at most 200.
    std::vector<std::uint32_t> ids;
    for (std::uint32_t id : tracked)
      if (rng() % 10 < 8) ids.push_back(id);
    while (ids.size() < 200 && rng() % 8 != 0) ids.push_back(next_id++);
    tracked = ids;
    f->count = static_cast<int>(ids.size());
    for (int i = 0; i < f->count; ++i) {
      f->id[i] = ids[static_cast<std::size_t>(i)];
      for (int c = 0; c < 3; ++c) f->z[3 * i + c] = coord(rng);
      f->right[i] = rng() % 3 != 0 ? 1 : 0;
    }
    const bool right_ok = kf % 50 < 40;
    ASSERT_EQ(kc::lm_add_features(*table, *f, kf, max_age, right_ok, pos), 0u) << "kf " << kf;
    for (int i = 0; i < f->count; ++i) {
      Landmark& l = model[f->id[i]];
      Obs o{kf, {f->z[3 * i], f->z[3 * i + 1], f->z[3 * i + 2]}, right_ok && f->right[i] != 0};
      l.obs.push_back(o);
      ++l.total;
      if (static_cast<int>(l.obs.size()) > max_age) l.obs.pop_front();
    }
    expect_equal(*table, model, static_cast<int>(kf));
    // A window of 8 keyframes: the oldest leaves; now and then a reset.
    if (kf - first >= 7) {
      kc::lm_remove_oldest(*table, first);
      for (auto it = model.begin(); it != model.end();)
        it = it->second.obs.front().kf == first ? model.erase(it) : std::next(it);
      ++first;
      expect_equal(*table, model, static_cast<int>(kf));
    }
    if (kf % 97 == 96) {
      kc::lm_keep_newest(*table, kf);
      Model kept;
      for (const auto& [id, l] : model)
        if (l.obs.back().kf == kf) {
          Landmark n;
          n.obs.push_back(l.obs.back());
          n.total = 1;
          kept.emplace(id, n);
        }
      model.swap(kept);
      first = kf;
      expect_equal(*table, model, static_cast<int>(kf));
    }
  }
  EXPECT_GT(next_id, 2000u);
}

TEST(ChipBeLandmarks, RefusesIdsOutOfOrder) {
  auto table = std::make_unique<kc::landmark_table>();
  auto f = std::make_unique<kc::be_features>();
  std::int16_t pos[navion::tops::kBeFeatures];
  kc::lm_clear(*table);
  f->count = 3;
  const std::uint32_t ids[3] = {5, 3, 9};
  for (int i = 0; i < 3; ++i) {
    f->id[i] = ids[i];
    f->z[3 * i] = f->z[3 * i + 1] = f->z[3 * i + 2] = i;
    f->right[i] = 0;
  }
  EXPECT_EQ(kc::lm_add_features(*table, *f, 0, 10, true, pos), kc::kLmErrUnsorted);
  ASSERT_EQ(table->count, 2);
  EXPECT_EQ(table->id[0], 5u);
  EXPECT_EQ(table->id[1], 9u);
}

}  // namespace
