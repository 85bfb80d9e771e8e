// The compile-time checks of the type library: range<Msb, Lsb>() bounds,
// set_range widths and bit_fill_hex evaluated at compile time with a bad
// digit must not compile, with the library's message; the same snippets
// with good arguments compile, under exceptions and without (as rtl_gen's
// front end compiles kernels).
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <memory>
#include <string>

namespace {

struct Result {
  int status = -1;
  std::string output;
};

// Compiles `body` (inside a function, after including fixed.h) with
// clang++ -fsyntax-only and the extra flags.
Result compile(const std::string& name, const std::string& body, const std::string& flags = "") {
  const std::string path = std::string(NAVION_SCRATCH) + "/static_check_" + name + ".cpp";
  {
    std::ofstream f(path);
    f << "#include \"navion/types/fixed.h\"\nusing namespace navion;\nvoid f() {\n"
      << body << "\n}\n";
  }
  const std::string cmd = std::string(NAVION_CLANG) + " -std=c++20 -fsyntax-only " + flags + " -I" +
                          NAVION_TYPES_INCLUDE + " " + path + " 2>&1; echo \"rc=$?\"";
  Result r;
  std::array<char, 4096> buf;
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  if (!p) return r;
  while (size_t n = fread(buf.data(), 1, buf.size(), p.get())) r.output.append(buf.data(), n);
  const std::size_t at = r.output.rfind("rc=");
  if (at != std::string::npos) r.status = std::stoi(r.output.substr(at + 3));
  return r;
}

void expect_rejected(const std::string& name, const std::string& body, const std::string& message) {
  const Result r = compile(name, body);
  EXPECT_NE(r.status, 0) << name << " compiled:\n" << body;
  EXPECT_NE(r.output.find(message), std::string::npos) << name << ": no \"" << message << "\" in\n"
                                                       << r.output;
}

TEST(StaticCheck, GoodArgumentsCompile) {
  const std::string body =
      "integer<8> x = 1; x.range<7, 0>() = integer<8, false>(3); x.set_range<3, "
      "0>(integer<4>(1));\n"
      "(void)x.range<3, 3>(); constexpr auto c = [] { integer<8> y{}; y.bit_fill_hex(\"7f\");"
      " return y; }(); static_assert(c.to_int() == 127); x.bit_fill_hex(\"12\");";
  for (const std::string flags : {"", "-fno-exceptions -fno-rtti -DNAVION_SYNTHESIS=1"}) {
    const Result r = compile("good", body, flags);
    EXPECT_EQ(r.status, 0) << flags << "\n" << r.output;
  }
}

TEST(StaticCheck, RangeBoundsAreCheckedAtCompileTime) {
  expect_rejected("msb_below_lsb", "integer<8> x = 1; (void)x.range<2, 5>();",
                  "range<Msb, Lsb>: Msb < Lsb");
  expect_rejected("lsb_negative", "const integer<8> x = 1; (void)x.range<2, -1>();",
                  "range<Msb, Lsb>: Lsb is negative");
  expect_rejected("msb_too_high", "fixed<8, 4> x = 1; (void)x.range<8, 0>();",
                  "range<Msb, Lsb>: Msb is not below the width");
  expect_rejected("set_range_width", "integer<8> x = 1; x.set_range<3, 0>(integer<5>(1));",
                  "set_range<Msb, Lsb>(v): v must have Msb - Lsb + 1 bits");
  expect_rejected("range_to_range_width",
                  "integer<8> x = 1, y = 2; x.range<3, 0>() = y.range<4, 0>();",
                  "range assignment between ranges of different widths");
}

TEST(StaticCheck, BadHexDigitAtCompileTimeDoesNotCompile) {
  expect_rejected("bad_hex",
                  "constexpr auto c = [] { integer<8> y{}; y.bit_fill_hex(\"1g\"); return y; }();"
                  " (void)c;",
                  "bad_hex_digit");
}

}  // namespace
