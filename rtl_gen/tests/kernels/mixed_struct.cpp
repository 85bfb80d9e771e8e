#include "mixed_struct.h"

#include <navion/types/fixed.h>

namespace {

using inten = navion::integer<12, false>;
using grad = navion::integer<13, true>;
using gsq = navion::integer<32, false>;
using gcross = navion::integer<33, true>;

template <int N>
struct window {
  inten t[N];
  grad gx[N];
  grad gy[N];
  gsq gxx;
  gcross gxy;
  gsq gyy;
};

template <int N>
void load_window(const uint16_t* in, window<N>& w) {
  gsq axx = 0;
  gcross axy = 0;
  gsq ayy = 0;
  for (int i = 0; i < N; ++i) {
    w.t[i] = inten(in[i]);
    const grad dx = grad(int(in[i + 1] & 0xfff) - int(in[i] & 0xfff));
    const grad dy = grad(int(in[i + 2] & 0xfff) - int(in[i] & 0xfff));
    w.gx[i] = dx;
    w.gy[i] = dy;
    axx = gsq(axx + dx * dx);
    axy = gcross(axy + dx * dy);
    ayy = gsq(ayy + dy * dy);
  }
  w.gxx = axx;
  w.gxy = axy;
  w.gyy = ayy;
}

}  // namespace

int64_t mixed_struct(const uint16_t* in, int32_t* out) {
  window<16> w;
  load_window<16>(in, w);
  int32_t s = 0;
  for (int i = 0; i < 16; ++i) {
    s += int32_t(w.t[15 - i].to_int64()) * int32_t(w.gx[i].to_int64()) -
         int32_t(w.gy[(i * 5) & 15].to_int64());
  }
  out[0] = s;
  out[1] = int32_t(w.gxx.to_int64() >> 1);
  // The sums exceed 16 bits: a truncating bank would lose their upper bits.
  return w.gxx.to_int64() + (w.gxy.to_int64() << 3) - w.gyy.to_int64() * 5;
}
