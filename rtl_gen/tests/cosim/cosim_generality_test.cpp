// The generality suite (rtl_gen/tests/generality/): each program's own check
// passes natively and in RTL, the RTL is bit-exact against the native build,
// and both agree with an independent reference (published test vectors, the
// host's binary64 arithmetic, a direct DFT, closed forms). With
// NAVION_GENERALITY_TABLE=<file>, the Table test writes the suite's figures.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "gen_aes128_rtl.h"
#include "gen_crc_rtl.h"
#include "gen_g711_rtl.h"
#include "gen_huffman_rtl.h"
#include "gen_ntt_rtl.h"
#include "gen_risc_rtl.h"
#include "gen_rsa_rtl.h"
#include "gen_sha256_rtl.h"
#include "gen_sieve_rtl.h"
#include "gen_softfloat_rtl.h"
#include "navion/kernel_exit.h"

namespace {

std::vector<uint8_t> bytes(const std::string& s) { return {s.begin(), s.end()}; }

TEST(CosimGenerality, Sha256MatchesFips180Vectors) {
  struct Vector {
    std::string msg;
    uint32_t digest[8];
  };
  const Vector vectors[] = {{"",
                             {0xe3b0c442, 0x98fc1c14, 0x9afbf4c8, 0x996fb924, 0x27ae41e4,
                              0x649b934c, 0xa495991b, 0x7852b855}},
                            {"abc",
                             {0xba7816bf, 0x8f01cfea, 0x414140de, 0x5dae2223, 0xb00361a3,
                              0x96177a9c, 0xb410ff61, 0xf20015ad}},
                            {"abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq",
                             {0x248d6a61, 0xd20638b8, 0xe5c02693, 0x0c3e6039, 0xa33ce459,
                              0x64ff2167, 0xf6ecedd4, 0x19db06c1}}};
  for (const Vector& v : vectors) {
    std::vector<uint8_t> m = bytes(v.msg);
    m.resize(120);
    uint32_t want[8], got[8];
    ASSERT_EQ(sha256(m.data(), int32_t(v.msg.size()), want), 0);
    ASSERT_EQ(rtl::sha256(m.data(), int32_t(v.msg.size()), got), 0) << "the RTL's own check";
    for (int i = 0; i < 8; ++i) {
      EXPECT_EQ(want[i], v.digest[i]) << "native, '" << v.msg << "' word " << i;
      EXPECT_EQ(got[i], v.digest[i]) << "RTL, '" << v.msg << "' word " << i;
    }
  }
}

TEST(CosimGenerality, Aes128MatchesFips197AndNative) {
  uint8_t key[16], in[16], want[16], got[16];
  for (int i = 0; i < 16; ++i) {
    key[i] = uint8_t(i);
    in[i] = uint8_t(i * 0x11);
  }
  const uint8_t c1[16] = {0x69, 0xc4, 0xe0, 0xd8, 0x6a, 0x7b, 0x04, 0x30,
                          0xd8, 0xcd, 0xb7, 0x80, 0x70, 0xb4, 0xc5, 0x5a};
  ASSERT_EQ(rtl::aes128(key, in, got), 0);
  EXPECT_EQ(std::memcmp(got, c1, 16), 0) << "FIPS 197 C.1 in RTL";
  std::mt19937 rng(2301);
  for (int t = 0; t < 3; ++t) {
    for (int i = 0; i < 16; ++i) {
      key[i] = uint8_t(rng());
      in[i] = uint8_t(rng());
    }
    ASSERT_EQ(aes128(key, in, want), 0);
    ASSERT_EQ(rtl::aes128(key, in, got), 0);
    EXPECT_EQ(std::memcmp(got, want, 16), 0) << "random block " << t;
  }
}

TEST(CosimGenerality, CrcMatchesCheckValues) {
  const std::vector<uint8_t> fox = bytes("The quick brown fox jumps over the lazy dog");
  uint32_t c32 = 0, c16 = 0, w32 = 0, w16 = 0;
  ASSERT_EQ(rtl::crc(fox.data(), int32_t(fox.size()), &c32, &c16), 0);
  EXPECT_EQ(c32, 0x414fa339u) << "CRC-32 of the fox sentence";
  ASSERT_EQ(crc(fox.data(), int32_t(fox.size()), &w32, &w16), 0);
  EXPECT_EQ(c16, w16);
  std::mt19937 rng(2302);
  std::vector<uint8_t> data(37);
  for (uint8_t& b : data) b = uint8_t(rng());
  ASSERT_EQ(rtl::crc(data.data(), int32_t(data.size()), &c32, &c16), 0);
  ASSERT_EQ(crc(data.data(), int32_t(data.size()), &w32, &w16), 0);
  EXPECT_EQ(c32, w32);
  EXPECT_EQ(c16, w16);
}

TEST(CosimGenerality, G711CodesAreConsistentAndBitExact) {
  std::mt19937 rng(2303);
  std::vector<int16_t> pcm(48);
  for (int16_t& s : pcm) s = int16_t(rng());
  pcm[0] = 0;
  pcm[1] = -32768;
  pcm[2] = 32767;
  std::vector<uint8_t> mu(48), a(48), wmu(48), wa(48);
  ASSERT_EQ(rtl::g711(pcm.data(), 48, mu.data(), a.data()), 0) << "RTL round trips";
  ASSERT_EQ(g711(pcm.data(), 48, wmu.data(), wa.data()), 0) << "native round trips";
  EXPECT_EQ(mu, wmu);
  EXPECT_EQ(a, wa);
  EXPECT_EQ(mu[0], 0xff) << "mu-law of 0 (G.711)";
  EXPECT_EQ(a[0], 0xd5) << "A-law of 0 (G.711)";
}

TEST(CosimGenerality, SieveCountsPrimes) {
  for (int32_t limit : {0, 2, 3, 100, 512}) {
    int32_t count = -1, digits = -1, want = 0, wantDigits = 0;
    for (int32_t v = 2; v < limit; ++v) {
      bool prime = true;
      for (int32_t d = 2; d * d <= v; ++d) prime = prime && v % d != 0;
      if (!prime) continue;
      ++want;
      for (int32_t x = v; x > 0; x /= 10) wantDigits += x % 10;
    }
    ASSERT_EQ(rtl::sieve(limit, &count, &digits), 0);
    EXPECT_EQ(count, want) << "limit " << limit;
    EXPECT_EQ(digits, wantDigits) << "limit " << limit;
  }
}

// A random binary64 of exponent in [-60, 60] (normal, as are the results).
uint64_t randomNormal(std::mt19937_64& rng) {
  const double m = 1.0 + double(rng() >> 12) * 0x1p-52;
  const int e = int(rng() % 121) - 60;
  return std::bit_cast<uint64_t>(std::ldexp((rng() & 1) ? -m : m, e));
}

TEST(CosimGenerality, SoftFloatMatchesTheHost) {
  std::mt19937_64 rng(2304);
  for (int t = 0; t < 40; ++t) {
    const uint64_t a = randomNormal(rng), b = randomNormal(rng);
    const double x = std::bit_cast<double>(a), y = std::bit_cast<double>(b);
    const double host[4] = {x + y, x - y, x * y, x / y};
    for (int op = 0; op < 4; ++op) {
      if (std::fpclassify(host[op]) != FP_NORMAL) continue;  // outside the stated domain
      const uint64_t got = rtl::softfloat(a, b, op);
      EXPECT_EQ(got, std::bit_cast<uint64_t>(host[op]))
          << "op " << op << " " << x << ", " << y << ": RTL " << std::bit_cast<double>(got);
      EXPECT_EQ(softfloat(a, b, op), got) << "native op " << op;
    }
  }
}

TEST(CosimGenerality, RiscInterpreterRunsItsProgram) {
  for (int32_t n : {0, 1, 7, 64, 300, 500}) {
    const int32_t seed = 0x5a5 + n;
    int32_t want = 0;
    for (int32_t i = 0; i < n && 10 * i + 4 <= 4096; ++i) want += i * i + (i ^ seed);
    int32_t steps = 0, wantSteps = 0;
    if (10 * n + 4 <= 4096) {
      const int32_t got = rtl::risc(n, seed, &steps);
      EXPECT_EQ(risc(n, seed, &wantSteps), got) << "native, n " << n;
      EXPECT_EQ(steps, wantSteps);
      EXPECT_EQ(got, want) << "n " << n;
      EXPECT_EQ(steps, 10 * n + 4) << "n " << n;
    } else {
      // Out of steps: exit(2) from both builds, after *steps is written.
      int gotStatus = -1, wantStatus = -1;
      try {
        rtl::risc(n, seed, &steps);
      } catch (const navion::kernel_exit& e) {
        gotStatus = e.aborted() ? -2 : e.status();
      }
      try {
        risc(n, seed, &wantSteps);
      } catch (const navion::kernel_exit& e) {
        wantStatus = e.aborted() ? -2 : e.status();
      }
      EXPECT_EQ(wantStatus, 2) << "native, n " << n;
      EXPECT_EQ(gotStatus, 2) << "RTL, n " << n;
      EXPECT_EQ(steps, 4096) << "the step bound, n " << n;
      EXPECT_EQ(wantSteps, 4096) << "native, n " << n;
    }
  }
}

TEST(CosimGenerality, HuffmanRoundTripsJpegDcTable) {
  const int kSize[12] = {2, 3, 3, 3, 3, 3, 4, 5, 6, 7, 8, 9};  // T.81 table K.3
  std::mt19937 rng(2305);
  std::vector<uint8_t> sym(150);
  for (uint8_t& s : sym) s = uint8_t(rng() % 12);
  for (int32_t n : {1, 17, 150}) {
    std::vector<uint32_t> words(64), want(64);
    int32_t bits = 0, wantBits = 0, total = 0;
    for (int32_t i = 0; i < n; ++i) total += kSize[sym[size_t(i)]];
    ASSERT_EQ(rtl::huffman(sym.data(), n, words.data(), &bits), 0) << "n " << n;
    ASSERT_EQ(huffman(sym.data(), n, want.data(), &wantBits), 0);
    EXPECT_EQ(bits, total) << "n " << n;
    EXPECT_EQ(words, want) << "n " << n;
  }
}

TEST(CosimGenerality, NttMatchesADirectTransform) {
  std::mt19937 rng(2306);
  const uint64_t p = 65537;
  uint64_t root = 1;
  for (int i = 0; i < 4096; ++i) root = root * 3 % p;  // 3^(65536/16)
  for (int t = 0; t < 3; ++t) {
    uint32_t x[16], y[16], orig[16];
    for (uint32_t& v : orig) v = uint32_t(rng() % p);
    std::memcpy(x, orig, sizeof x);
    std::memcpy(y, orig, sizeof y);
    ASSERT_EQ(rtl::ntt(x), 0) << "the RTL's round trip";
    ASSERT_EQ(ntt(y), 0) << "the native round trip";
    for (int k = 0; k < 16; ++k) {
      uint64_t wk = 1;
      for (int i = 0; i < k; ++i) wk = wk * root % p;
      uint64_t sum = 0, w = 1;
      for (int i = 0; i < 16; ++i, w = w * wk % p) sum = (sum + orig[i] * w) % p;
      EXPECT_EQ(x[k], sum) << "X[" << k << "], case " << t;
      EXPECT_EQ(y[k], x[k]) << "native X[" << k << "]";
    }
  }
}

TEST(CosimGenerality, RsaDecryptsWhatItEncrypts) {
  uint32_t digest = 0, want = 0;
  ASSERT_EQ(rtl::rsa(1000, 64, &digest), 0);
  ASSERT_EQ(rsa(1000, 64, &want), 0);
  EXPECT_EQ(digest, want);
  // The textbook pair: 65^17 mod 3233 = 2790.
  uint32_t c = 0;
  ASSERT_EQ(rtl::rsa(65, 1, &c), 0);
  EXPECT_EQ(c, 2790u);
}

// The suite's figures: one representative call of each program, its
// cycles, and the report's states, register and memory bits, rtl_gen time.
TEST(CosimGenerality, Table) {
  struct Row {
    const char* program;
    const char* language;
    const char* call;
    uint64_t cycles;
    const char* stats;
  };
  std::vector<Row> rows;
  {
    std::vector<uint8_t> m = bytes("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq");
    m.resize(120);
    uint32_t d[8];
    ASSERT_EQ(rtl::sha256(m.data(), 56, d), 0);
    rows.push_back({"SHA-256", "C", "56-byte message (2 blocks) + self-check", rtl::sha256_cycles(),
                    GEN_SHA256_STATS});
  }
  {
    uint8_t k[16] = {}, in[16] = {}, out[16];
    ASSERT_EQ(rtl::aes128(k, in, out), 0);
    rows.push_back(
        {"AES-128", "C", "1 block + FIPS 197 self-check", rtl::aes128_cycles(), GEN_AES128_STATS});
  }
  {
    const std::vector<uint8_t> d = bytes("123456789");
    uint32_t a, b;
    ASSERT_EQ(rtl::crc(d.data(), 9, &a, &b), 0);
    rows.push_back(
        {"CRC-32 + CRC-16", "C", "9 bytes + self-check", rtl::crc_cycles(), GEN_CRC_STATS});
  }
  {
    std::vector<int16_t> pcm(32, 1234);
    std::vector<uint8_t> mu(32), a(32);
    ASSERT_EQ(rtl::g711(pcm.data(), 32, mu.data(), a.data()), 0);
    rows.push_back({"G.711 mu/A-law", "C", "32 samples + 2 x 256-code check", rtl::g711_cycles(),
                    GEN_G711_STATS});
  }
  {
    int32_t c, d;
    ASSERT_EQ(rtl::sieve(512, &c, &d), 0);
    rows.push_back({"Sieve + decimal digits", "C", "primes below 512, twice", rtl::sieve_cycles(),
                    GEN_SIEVE_STATS});
  }
  {
    rtl::softfloat(std::bit_cast<uint64_t>(1.5), std::bit_cast<uint64_t>(3.25), 3);
    rows.push_back({"Soft-float binary64", "C++", "one divide (add, mul: fewer)",
                    rtl::softfloat_cycles(), GEN_SOFTFLOAT_STATS});
  }
  {
    int32_t steps;
    rtl::risc(100, 7, &steps);
    rows.push_back(
        {"RISC interpreter", "C++", "1,004 instructions", rtl::risc_cycles(), GEN_RISC_STATS});
  }
  {
    std::vector<uint8_t> sym(100);
    for (size_t i = 0; i < sym.size(); ++i) sym[i] = uint8_t(i % 12);
    std::vector<uint32_t> w(64);
    int32_t bits;
    ASSERT_EQ(rtl::huffman(sym.data(), 100, w.data(), &bits), 0);
    rows.push_back({"JPEG DC Huffman", "C++", "100 symbols encoded and decoded",
                    rtl::huffman_cycles(), GEN_HUFFMAN_STATS});
  }
  {
    uint32_t x[16];
    for (uint32_t i = 0; i < 16; ++i) x[i] = i * 977;
    ASSERT_EQ(rtl::ntt(x), 0);
    rows.push_back(
        {"NTT-16 (FFT mod 65537)", "C++", "forward + inverse", rtl::ntt_cycles(), GEN_NTT_STATS});
  }
  {
    uint32_t d;
    ASSERT_EQ(rtl::rsa(1000, 64, &d), 0);
    rows.push_back({"RSA (n = 3233)", "C++", "64 messages encrypted and decrypted",
                    rtl::rsa_cycles(), GEN_RSA_STATS});
  }
  std::string table =
      "| program | language | call | cycles | states | register bits | memory bits | rtl_gen s "
      "|\n|---|---|---|---:|---:|---:|---:|---:|\n";
  for (const Row& r : rows) {
    std::ifstream in(r.stats);
    ASSERT_TRUE(in) << r.stats;
    const nlohmann::json j = nlohmann::json::parse(in);
    EXPECT_GT(r.cycles, 0u) << r.program;
    char line[512];
    std::snprintf(line, sizeof line, "| %s | %s | %s | %llu | %d | %llu | %llu | %.2f |\n",
                  r.program, r.language, r.call, static_cast<unsigned long long>(r.cycles),
                  j.at("states").get<int>(), j.at("register_bits").get<unsigned long long>(),
                  j.at("memory_bits").get<unsigned long long>(),
                  j.at("kernel").at("compile_seconds").get<double>());
    table += line;
  }
  std::printf("%s", table.c_str());
  if (const char* path = std::getenv("NAVION_GENERALITY_TABLE")) {
    std::ofstream out(path);
    out << table;
    ASSERT_TRUE(out.good()) << path;
  }
}

}  // namespace
