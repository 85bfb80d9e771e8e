#include "navion/be/be_tops.h"

using namespace navion::tops;
namespace bk = navion::kernels::be;

extern "C" void navion_be_track_top(
    int op, int k, int f, int a, int obs_kf, const std::uint64_t z[3], int right,
    be_track_ptr sparse[kBeHorizon * kBeFeatures * kBeAge], std::uint64_t dense_z[3 * kBeDenseObs],
    be_track_kf dense_kf[kBeDenseObs], be_track_bit dense_right[kBeDenseObs],
    be_track_ptr free_list[kBeDenseObs], int free_count[1], int* obs_kf_out, std::uint64_t z_out[3],
    int* right_out, int result[2]) {
  using S = be_track_store;
  std::uint64_t(*zs)[3] = reinterpret_cast<std::uint64_t(*)[3]>(dense_z);
  int r = 0;
  switch (op) {
    case kTrackInit:
      bk::track_init<S>(sparse, free_list, free_count);
      break;
    case kTrackInsert:
      r = bk::track_insert<S>(sparse, zs, dense_kf, dense_right, free_list, free_count, k, f, a,
                              obs_kf, z, right != 0);
      break;
    case kTrackLookup: {
      bool rt = false;
      r = bk::track_lookup<S>(sparse, zs, dense_kf, dense_right, k, f, a, obs_kf_out, z_out, &rt);
      *right_out = rt ? 1 : 0;
      break;
    }
    case kTrackAgeOut:
      r = bk::track_age_out<S>(sparse, free_list, free_count, k);
      break;
    default:
      r = -1;
      break;
  }
  result[0] = r;
  result[1] = free_count[0];
}
