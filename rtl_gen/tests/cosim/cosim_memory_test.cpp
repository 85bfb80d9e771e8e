// Co-simulation of the memory coverage kernels (structs, pointers, ROM and
// RAM globals, local arrays, memcpy/memset, unrolled loops), bit-exact.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "adpcm_codec_rtl.h"
#include "global_rom_rtl.h"
#include "global_state_rtl.h"
#include "local_arrays_rtl.h"
#include "mem_copy_rtl.h"
#include "mini_cipher_rtl.h"
#include "pointer_walk_rtl.h"
#include "struct_array_rtl.h"
#include "unroll_pragma_rtl.h"

namespace {

TEST(CosimMemory, StructArray) {
  std::mt19937 rng(21);
  std::vector<Particle> a(40);
  for (Particle& p : a)
    p = {int32_t(rng() % 2000) - 1000, int16_t(int(rng() % 200) - 100), uint8_t(rng() & 1),
         uint8_t(rng() % 210)};
  std::vector<Particle> b = a;
  for (int step = 0; step < 4; ++step) {
    int32_t rw = struct_array(a.data(), 40, 900);
    int32_t rg = rtl::struct_array(b.data(), 40, 900);
    ASSERT_EQ(rg, rw) << "step " << step;
    for (size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(b[i].x, a[i].x) << i;
      ASSERT_EQ(b[i].vx, a[i].vx) << i;
      ASSERT_EQ(b[i].alive, a[i].alive) << i;
      ASSERT_EQ(b[i].age, a[i].age) << i;
    }
  }
}

TEST(CosimMemory, PointerWalk) {
  std::mt19937 rng(22);
  for (int n : {2, 3, 17, 64}) {
    std::vector<int16_t> in(static_cast<size_t>(n)), got(static_cast<size_t>(n)),
        want(static_cast<size_t>(n));
    for (int16_t& x : in) x = int16_t(rng());
    pointer_walk(in.data(), want.data(), n);
    rtl::pointer_walk(in.data(), got.data(), n);
    ASSERT_EQ(got, want) << "n=" << n;
  }
}

TEST(CosimMemory, GlobalRom) {
  std::mt19937 rng(23);
  std::vector<uint8_t> d(100);
  for (uint8_t& x : d) x = uint8_t(rng());
  const char* check = "123456789";
  EXPECT_EQ(rtl::global_rom(reinterpret_cast<const uint8_t*>(check), 9),
            0xcbf43926u);  // the CRC-32 check value
  for (int n : {0, 1, 50, 100})
    ASSERT_EQ(rtl::global_rom(d.data(), n), global_rom(d.data(), n)) << "n=" << n;
}

TEST(CosimMemory, GlobalStatePersistsAcrossCalls) {
  std::mt19937 rng(24);
  for (int i = 0; i < 30; ++i) {
    uint32_t x = rng();
    ASSERT_EQ(rtl::global_state(x), global_state(x)) << "call " << i;
  }
}

TEST(CosimMemory, LocalArrays) {
  std::mt19937 rng(25);
  std::vector<uint8_t> d(150);
  for (uint8_t& x : d) x = uint8_t(rng());
  for (int n : {1, 20, 150})
    ASSERT_EQ(rtl::local_arrays(d.data(), n), local_arrays(d.data(), n)) << "n=" << n;
}

TEST(CosimMemory, MemCopy) {
  std::mt19937 rng(26);
  constexpr int n = 20;
  std::vector<Rec> in(n), got(n), want(n);
  for (Rec& r : in) r = {int32_t(rng()), {int32_t(rng()), int32_t(rng()), int32_t(rng())}};
  int32_t sg[40], sw[40];
  mem_copy(in.data(), want.data(), sw, n);
  rtl::mem_copy(in.data(), got.data(), sg, n);
  EXPECT_EQ(0, std::memcmp(got.data(), want.data(), sizeof(Rec) * n));
  EXPECT_EQ(0, std::memcmp(sg, sw, sizeof(sg)));
}

TEST(CosimMemory, UnrollPragma) {
  std::mt19937 rng(27);
  constexpr int n = 50;
  std::vector<int16_t> x(n);
  std::vector<int32_t> got(n), want(n);
  for (int16_t& v : x) v = int16_t(rng());
  unroll_pragma(x.data(), want.data(), n);
  rtl::unroll_pragma(x.data(), got.data(), n);
  EXPECT_EQ(got, want);
}

TEST(CosimMemory, MiniCipher) {
  std::mt19937_64 rng(28);
  constexpr int n = 16;
  std::vector<uint64_t> in(n), got(n), want(n);
  for (uint64_t& v : in) v = rng();
  uint32_t key[4] = {uint32_t(rng()), uint32_t(rng()), uint32_t(rng()), uint32_t(rng())};
  mini_cipher(in.data(), want.data(), n, key);
  rtl::mini_cipher(in.data(), got.data(), n, key);
  EXPECT_EQ(got, want);
}

TEST(CosimMemory, AdpcmCodec) {
  constexpr int n = 400;
  std::vector<int16_t> pcm(n), dec_g(n), dec_w(n);
  std::vector<uint8_t> codes_g(n / 2), codes_w(n / 2);
  std::mt19937 rng(29);
  double phase = 0;
  for (int i = 0; i < n; ++i) {  // a chirp plus noise
    phase += 0.01 + 0.0004 * i;
    pcm[size_t(i)] = int16_t(12000.0 * __builtin_sin(phase) + double(int(rng() % 2001) - 1000));
  }
  int32_t ew = adpcm_codec(pcm.data(), codes_w.data(), dec_w.data(), n);
  int32_t eg = rtl::adpcm_codec(pcm.data(), codes_g.data(), dec_g.data(), n);
  EXPECT_EQ(eg, ew);
  EXPECT_EQ(codes_g, codes_w);
  EXPECT_EQ(dec_g, dec_w);
  std::printf("adpcm_codec: %llu cycles for %d samples\n",
              (unsigned long long)rtl::adpcm_codec_cycles(), n);
}

}  // namespace
