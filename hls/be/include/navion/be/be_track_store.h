// Feature-track storage of the back end as the paper's two-stage memory
// (section 4.2, Fig. 10-c): a sparse table with one entry per
// (keyframe, feature, age) = 20 x 200 x 10 = 40,000 entries that holds
// 12-bit pointers into a dense memory of 4,000 observations (200 features
// per keyframe over a 20-keyframe horizon), each the keyframe it was seen
// in (5 bits), the rectified measurement (u_l, v, u_r) in double and a
// right-image flag.
//
// Addressing: a track lives in the row of the keyframe slot where it
// started (circular over the horizon) and the feature index it got there;
// its a-th observation (a < age) is entry (k, f, a). Marginalizing keyframe
// slot k ends every track that started there (golden's rule: a landmark
// observed at the oldest keyframe goes into the prior), so age_out(k) frees
// the whole row of k and returns its dense words to a free list (a stack of
// 12-bit pointers). The all-ones pointer marks an empty entry.
#pragma once

#include <cstdint>

#include "navion/hls_pragmas.h"
#include "navion/types/integer.h"

NAVION_KERNEL_BEGIN

namespace navion::kernels::be {

enum track_status : int {
  kTrackOk = 0,
  kTrackOutOfRange = 1,  // keyframe, feature, age or observation keyframe outside the table
  kTrackOccupied = 2,    // insert on an entry that already holds an observation
  kTrackFull = 3,        // no free dense word
  kTrackMissing = 4,     // lookup of an empty entry
};

template <int KF, int FEAT, int AGE, int DENSE, int PTR_BITS = 12, int KF_BITS = 5>
struct track_store {
  static_assert((1 << PTR_BITS) > DENSE, "the all-ones pointer must stay free as the empty mark");
  static_assert((1 << KF_BITS) >= KF, "keyframe id field too narrow");
  using ptr = integer<PTR_BITS, false>;
  using kf_id = integer<KF_BITS, false>;
  static constexpr int kKeyframes = KF;
  static constexpr int kFeatures = FEAT;
  static constexpr int kAge = AGE;
  static constexpr int kDenseWords = DENSE;
  static constexpr int kEntries = KF * FEAT * AGE;
  static constexpr int kNull = (1 << PTR_BITS) - 1;

  ptr sparse[kEntries];       // stage 1
  std::uint64_t z[DENSE][3];  // stage 2: u_l, v, u_r (pixels), binary64 bits
  kf_id obs_kf[DENSE];        // keyframe slot of the observation
  integer<1, false> right[DENSE];
  ptr free_list[DENSE];  // stack of free dense words
  int free_count;

  static constexpr int index(int k, int f, int a) { return (k * FEAT + f) * AGE + a; }
  static constexpr int bits_sparse() { return kEntries * PTR_BITS; }
  static constexpr int bits_dense() { return DENSE * (3 * 64 + KF_BITS + 1); }  // NOLINT
  static constexpr int bits_free_list() { return DENSE * PTR_BITS; }
};

// The operations on the store's arrays (the form a top with one port per
// array calls; rtl_gen keeps arrays of different element types in separate
// banks only when they are separate objects), and on the struct.
template <class S>
void track_init(typename S::ptr* sparse, typename S::ptr* free_list, int* free_count) {
track_clear:
  for (int e = 0; e < S::kEntries; ++e) sparse[e] = typename S::ptr(S::kNull);
track_free:
  for (int d = 0; d < S::kDenseWords; ++d) free_list[d] = typename S::ptr(S::kDenseWords - 1 - d);
  *free_count = S::kDenseWords;
}

template <class S>
NAVION_INLINE bool track_in_range(int k, int f, int a) {
  return k >= 0 && k < S::kKeyframes && f >= 0 && f < S::kFeatures && a >= 0 && a < S::kAge;
}

template <class S>
int track_insert(typename S::ptr* sparse, std::uint64_t (*zs)[3], typename S::kf_id* kfs,
                 integer<1, false>* rights, typename S::ptr* free_list, int* free_count, int k,
                 int f, int a, int obs_kf, const std::uint64_t z[3], bool right) {
  if (!track_in_range<S>(k, f, a) || obs_kf < 0 || obs_kf >= S::kKeyframes) return kTrackOutOfRange;
  const int e = S::index(k, f, a);
  if (static_cast<int>(sparse[e].to_int64()) != S::kNull) return kTrackOccupied;
  const int n = *free_count;
  if (n == 0) return kTrackFull;
  *free_count = n - 1;
  const typename S::ptr p = free_list[n - 1];
  const int d = static_cast<int>(p.to_int64());
  for (int c = 0; c < 3; ++c) zs[d][c] = z[c];
  kfs[d] = typename S::kf_id(obs_kf);
  rights[d] = integer<1, false>(right ? 1 : 0);
  sparse[e] = p;
  return kTrackOk;
}

// Reads entry (k, f, a): its observation keyframe, measurement and flag.
template <class S>
int track_lookup(const typename S::ptr* sparse, const std::uint64_t (*zs)[3],
                 const typename S::kf_id* kfs, const integer<1, false>* rights, int k, int f, int a,
                 int* obs_kf, std::uint64_t z[3], bool* right) {
  if (!track_in_range<S>(k, f, a)) return kTrackOutOfRange;
  const int p = static_cast<int>(sparse[S::index(k, f, a)].to_int64());
  if (p == S::kNull) return kTrackMissing;
  NAVION_UNROLL_FULL
  for (int c = 0; c < 3; ++c) z[c] = zs[p][c];
  *obs_kf = static_cast<int>(kfs[p].to_int64());
  *right = rights[p].to_int64() != 0;
  return kTrackOk;
}

// The dense words of track (k, f) in age order, empty entries left out:
// the count, the words in p[0 .. count - 1] (k, f in range).
template <class S>
int track_pointers(const typename S::ptr* sparse, int k, int f, int p[S::kAge]) {
  int count = 0;
track_pointers_ages:
  NAVION_PIPELINE(1)
  for (int a = 0; a < S::kAge; ++a) {
    const int q = static_cast<int>(sparse[S::index(k, f, a)].to_int64());
    if (q != S::kNull) p[count++] = q;
  }
  return count;
}

// Frees every entry of keyframe row k; returns how many held observations.
template <class S>
int track_age_out(typename S::ptr* sparse, typename S::ptr* free_list, int* free_count, int k) {
  if (k < 0 || k >= S::kKeyframes) return 0;
  int freed = 0, n = *free_count;
track_age_out_row:
  for (int e = S::index(k, 0, 0); e < S::index(k + 1, 0, 0); ++e) {
    const typename S::ptr p = sparse[e];
    if (static_cast<int>(p.to_int64()) == S::kNull) continue;
    free_list[n] = p;
    ++n;
    sparse[e] = typename S::ptr(S::kNull);
    ++freed;
  }
  *free_count = n;
  return freed;
}

template <class S>
void track_init(S& s) {
  track_init<S>(s.sparse, s.free_list, &s.free_count);
}
template <class S>
int track_insert(S& s, int k, int f, int a, int obs_kf, const std::uint64_t z[3], bool right) {
  return track_insert<S>(s.sparse, s.z, s.obs_kf, s.right, s.free_list, &s.free_count, k, f, a,
                         obs_kf, z, right);
}
template <class S>
int track_lookup(const S& s, int k, int f, int a, int* obs_kf, std::uint64_t z[3], bool* right) {
  return track_lookup<S>(s.sparse, s.z, s.obs_kf, s.right, k, f, a, obs_kf, z, right);
}
template <class S>
int track_pointers(const S& s, int k, int f, int p[S::kAge]) {
  return track_pointers<S>(s.sparse, k, f, p);
}
template <class S>
int track_age_out(S& s, int k) {
  return track_age_out<S>(s.sparse, s.free_list, &s.free_count, k);
}

}  // namespace navion::kernels::be

NAVION_KERNEL_END
