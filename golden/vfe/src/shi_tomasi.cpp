#include "navion/golden/vfe/shi_tomasi.h"

#include <algorithm>
#include <array>
#include <cassert>
#include <cmath>

namespace navion::golden::vfe {

const char* to_string(DetectStatus s) {
  switch (s) {
    case DetectStatus::kOk:
      return "ok";
    case DetectStatus::kNoCandidates:
      return "no candidates";
  }
  return "?";
}

namespace {

inline int reflect101(int i, int n) {
  if (n == 1) return 0;
  while (i < 0 || i >= n) i = i < 0 ? -i : 2 * n - 2 - i;
  return i;
}

// Unnormalized box sum of side `k` (anchor at the centre, (k-1)/2 before),
// borders reflected 101, separable; the interior without index checks.
void box_sum(const cv::Mat1f& src, cv::Mat1f& dst, cv::Mat1f& tmp, int k) {
  const int w = src.cols, h = src.rows, a = k / 2;
  const int lo = std::min(a, w), hi = std::max(lo, w - (k - a) + 1);  // interior columns [lo, hi)
  tmp.create(h, w);
  for (int y = 0; y < h; ++y) {
    const float* s = src[y];
    float* t = tmp[y];
    std::fill(t, t + w, 0.f);
    for (int i = -a; i < k - a; ++i)
      for (int x = lo; x < hi; ++x) t[x] += s[x + i];
    for (int x = 0; x < w; ++x) {
      if (x == lo) x = hi;
      if (x >= w) break;
      float v = 0;
      for (int i = -a; i < k - a; ++i) v += s[reflect101(x + i, w)];
      t[x] = v;
    }
  }
  dst.create(h, w);
  for (int y = 0; y < h; ++y) {
    float* d = dst[y];
    std::fill(d, d + w, 0.f);
    for (int i = -a; i < k - a; ++i) {
      const float* t = tmp[reflect101(y + i, h)];
      for (int x = 0; x < w; ++x) d[x] += t[x];
    }
  }
}

}  // namespace

void ShiTomasiDetector::score(const cv::Mat& grey8, cv::Mat1f& out) {
  assert(grey8.type() == CV_8UC1);
  const int w = grey8.cols, h = grey8.rows, k = params_.block_size;
  const float scale = 1.f / (4.f * static_cast<float>(k) * 255.f);
  sxx_.create(h, w);
  sxy_.create(h, w);
  syy_.create(h, w);
  for (int y = 0; y < h; ++y) {
    const std::uint8_t* up = grey8.ptr<std::uint8_t>(reflect101(y - 1, h));
    const std::uint8_t* mid = grey8.ptr<std::uint8_t>(y);
    const std::uint8_t* dn = grey8.ptr<std::uint8_t>(reflect101(y + 1, h));
    float* oxx = sxx_[y];
    float* oxy = sxy_[y];
    float* oyy = syy_[y];
    const auto at = [&](int x, int l, int r) {
      const int idx = (up[r] - up[l]) + 2 * (mid[r] - mid[l]) + (dn[r] - dn[l]);
      const int idy = (dn[l] - up[l]) + 2 * (dn[x] - up[x]) + (dn[r] - up[r]);
      const float dx = static_cast<float>(idx) * scale, dy = static_cast<float>(idy) * scale;
      oxx[x] = dx * dx;
      oxy[x] = dx * dy;
      oyy[x] = dy * dy;
    };
    at(0, reflect101(-1, w), reflect101(1, w));
    for (int x = 1; x + 1 < w; ++x) at(x, x - 1, x + 1);
    if (w > 1) at(w - 1, reflect101(w - 2, w), reflect101(w, w));
  }
  box_sum(sxx_, sxx_, tmp_, k);
  box_sum(sxy_, sxy_, tmp_, k);
  box_sum(syy_, syy_, tmp_, k);
  out.create(h, w);
  for (int y = 0; y < h; ++y) {
    const float* a = sxx_[y];
    const float* b = sxy_[y];
    const float* c = syy_[y];
    float* o = out[y];
    for (int x = 0; x < w; ++x) {
      const float ha = a[x] * 0.5f, hc = c[x] * 0.5f;
      o[x] = (ha + hc) - std::sqrt((ha - hc) * (ha - hc) + b[x] * b[x]);
    }
  }
}

int ShiTomasiDetector::cell_of(float x, float y, int width, int height) const {
  const int cx = std::clamp(
      static_cast<int>(x * static_cast<float>(params_.grid_cols) / static_cast<float>(width)), 0,
      params_.grid_cols - 1);
  const int cy = std::clamp(
      static_cast<int>(y * static_cast<float>(params_.grid_rows) / static_cast<float>(height)), 0,
      params_.grid_rows - 1);
  return cy * params_.grid_cols + cx;
}

DetectStatus ShiTomasiDetector::detect(const cv::Mat& grey8, std::vector<Candidate>& candidates) {
  candidates.clear();
  score(grey8, score_);
  const int w = grey8.cols, h = grey8.rows, b = std::max(params_.border, 1);
  float best = 0.f;
  for (int y = b; y < h - b; ++y) {
    const float* s = score_[y];
    for (int x = b; x < w - b; ++x) best = std::max(best, s[x]);
  }
  const float thr = std::max(static_cast<float>(params_.quality_level) * best,
                             static_cast<float>(params_.min_score));
  if (best <= 0.f || best < thr) return DetectStatus::kNoCandidates;

  // 3x3 local maxima (ties broken towards the later pixel, as dilate-compare),
  // gathered per grid cell.
  const int cells = params_.grid_cols * params_.grid_rows;
  if (static_cast<int>(per_cell_.size()) != cells)
    per_cell_.resize(static_cast<std::size_t>(cells));
  for (auto& v : per_cell_) v.clear();
  for (int y = b; y < h - b; ++y) {
    const float* up = score_[y - 1];
    const float* s = score_[y];
    const float* dn = score_[y + 1];
    for (int x = b; x < w - b; ++x) {
      const float v = s[x];
      // Not below the earlier neighbours, above the later ones (branch-free maxima).
      const float before = std::max(std::max(up[x - 1], up[x]), std::max(up[x + 1], s[x - 1]));
      const float after = std::max(std::max(s[x + 1], dn[x - 1]), std::max(dn[x], dn[x + 1]));
      if (!((v >= thr) & (v >= before) & (v > after))) continue;
      const int cell = cell_of(static_cast<float>(x), static_cast<float>(y), w, h);
      per_cell_[static_cast<std::size_t>(cell)].push_back(
          {static_cast<float>(x), static_cast<float>(y), v, cell});
    }
  }
  // The best max_candidates / cells of each cell, by falling score.
  const auto per_cell = static_cast<std::size_t>(params_.max_candidates / cells);
  const auto by_score = [](const Candidate& a, const Candidate& c) {
    return a.score != c.score ? a.score > c.score : (a.y != c.y ? a.y < c.y : a.x < c.x);
  };
  for (auto& v : per_cell_) {
    const std::size_t keep = std::min(per_cell, v.size());
    std::partial_sort(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(keep), v.end(), by_score);
    candidates.insert(candidates.end(), v.begin(), v.begin() + static_cast<std::ptrdiff_t>(keep));
  }
  return candidates.empty() ? DetectStatus::kNoCandidates : DetectStatus::kOk;
}

std::vector<cv::Point2f> ShiTomasiDetector::select(const cv::Mat& grey8,
                                                   const std::vector<Candidate>& candidates,
                                                   std::span<const cv::Point2f> existing,
                                                   int needed) const {
  std::vector<cv::Point2f> chosen;
  if (needed <= 0 || candidates.empty()) return chosen;
  const int cells = params_.grid_cols * params_.grid_rows;
  const float d2 = static_cast<float>(params_.min_distance * params_.min_distance);
  const auto far_enough = [&](const Candidate& c) {
    for (const auto& p : existing)
      if ((p.x - c.x) * (p.x - c.x) + (p.y - c.y) * (p.y - c.y) < d2) return false;
    for (const auto& p : chosen)
      if ((p.x - c.x) * (p.x - c.x) + (p.y - c.y) * (p.y - c.y) < d2) return false;
    return true;
  };
  // Per cell: the range of its candidates in the list and the next to try.
  std::vector<std::size_t> next(static_cast<std::size_t>(cells), 0),
      end(static_cast<std::size_t>(cells), 0);
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    const auto c = static_cast<std::size_t>(candidates[i].cell);
    if (end[c] == 0) next[c] = i;
    end[c] = i + 1;
  }
  std::vector<int> count(static_cast<std::size_t>(cells), 0);
  for (const auto& p : existing)
    ++count[static_cast<std::size_t>(cell_of(p.x, p.y, grey8.cols, grey8.rows))];

  chosen.reserve(static_cast<std::size_t>(needed));
  while (static_cast<int>(chosen.size()) < needed) {
    // The cell with the fewest features that still has candidates.
    int pick = -1;
    for (int c = 0; c < cells; ++c) {
      const auto u = static_cast<std::size_t>(c);
      if (next[u] < end[u] && (pick < 0 || count[u] < count[static_cast<std::size_t>(pick)]))
        pick = c;
    }
    if (pick < 0) break;
    const auto u = static_cast<std::size_t>(pick);
    while (next[u] < end[u]) {
      const Candidate& c = candidates[next[u]++];
      if (far_enough(c)) {
        chosen.emplace_back(c.x, c.y);
        ++count[u];
        break;
      }
    }
  }
  if (params_.subpixel)
    for (auto& p : chosen) p = refine(grey8, p);
  return chosen;
}

cv::Point2f ShiTomasiDetector::refine(const cv::Mat& grey8, cv::Point2f p0) const {
  constexpr int kMaxSide = 2 * 15 + 3;  // FdParams::check bounds the half window to 15
  const int hw = params_.subpixel_half_window;
  const int side = 2 * hw + 3;  // window plus one pixel each side for the central differences
  const int w = grey8.cols, h = grey8.rows;
  std::array<float, 2 * 15 + 1> weight;
  for (int k = 0; k <= 2 * hw; ++k) {
    const int i = k - hw;
    weight[static_cast<std::size_t>(k)] =
        std::exp(-static_cast<float>(i * i) / static_cast<float>(hw * hw));
  }
  std::array<float, kMaxSide * kMaxSide> patch;

  cv::Point2f p = p0;
  for (int it = 0; it < params_.subpixel_iterations; ++it) {
    // Bilinear patch centred on p (edge pixels replicated).
    const float fx = std::floor(p.x), fy = std::floor(p.y);
    const float a = p.x - fx, b = p.y - fy;
    const int ix = static_cast<int>(fx) - hw - 1, iy = static_cast<int>(fy) - hw - 1;
    for (int r = 0; r < side; ++r) {
      const std::uint8_t* r0 = grey8.ptr<std::uint8_t>(std::clamp(iy + r, 0, h - 1));
      const std::uint8_t* r1 = grey8.ptr<std::uint8_t>(std::clamp(iy + r + 1, 0, h - 1));
      for (int c = 0; c < side; ++c) {
        const int x0 = std::clamp(ix + c, 0, w - 1), x1 = std::clamp(ix + c + 1, 0, w - 1);
        patch[static_cast<std::size_t>(r) * side + c] = (1 - a) * (1 - b) * r0[x0] +
                                                        a * (1 - b) * r0[x1] +
                                                        (1 - a) * b * r1[x0] + a * b * r1[x1];
      }
    }
    double a11 = 0, a12 = 0, a22 = 0, b1 = 0, b2 = 0;
    for (int dy = -hw; dy <= hw; ++dy) {
      const int wy = dy + hw;  // weight index, 0 .. 2 hw
      const float* row = &patch[(static_cast<std::size_t>(wy) + 1) * side + hw + 1];
      for (int dx = -hw; dx <= hw; ++dx) {
        const int wx = dx + hw;
        const float wgt =
            weight[static_cast<std::size_t>(wy)] * weight[static_cast<std::size_t>(wx)];
        const float gx = 0.5f * (row[dx + 1] - row[dx - 1]);
        const float gy = 0.5f * (row[dx + side] - row[dx - side]);
        const double gxx = wgt * gx * gx, gxy = wgt * gx * gy, gyy = wgt * gy * gy;
        a11 += gxx;
        a12 += gxy;
        a22 += gyy;
        b1 += gxx * dx + gxy * dy;
        b2 += gxy * dx + gyy * dy;
      }
    }
    const double det = a11 * a22 - a12 * a12;
    if (!(det > 1e-9 * (a11 + a22) * (a11 + a22))) break;  // no corner: keep the estimate
    const cv::Point2f step(static_cast<float>((a22 * b1 - a12 * b2) / det),
                           static_cast<float>((a11 * b2 - a12 * b1) / det));
    p += step;
    // A refinement that leaves the window found no corner there.
    if (std::abs(p.x - p0.x) > static_cast<float>(hw) ||
        std::abs(p.y - p0.y) > static_cast<float>(hw))
      return p0;
    if (step.dot(step) <= params_.subpixel_epsilon * params_.subpixel_epsilon) break;
  }
  return p;
}

}  // namespace navion::golden::vfe
