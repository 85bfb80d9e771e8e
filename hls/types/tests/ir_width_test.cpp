// Compiles ir_width_kernel.cpp with clang 16 to LLVM IR, the way an HLS
// front end does (no clang optimization; then inlining, SROA and
// instcombine, with the data layout's native integer widths removed so that
// instcombine does not widen i24 to a "legal" i32), and checks that the
// integer widths are the declared ones: the fixed-point types reach rtl_gen
// as exactly-sized arithmetic.
#include <gtest/gtest.h>

#include <array>
#include <cstdio>
#include <map>
#include <memory>
#include <regex>
#include <sstream>
#include <string>

namespace {

std::string run(const std::string& cmd) {
  std::array<char, 4096> buf;
  std::string out;
  std::unique_ptr<FILE, int (*)(FILE*)> p(popen(cmd.c_str(), "r"), pclose);
  if (!p) return out;
  while (size_t n = fread(buf.data(), 1, buf.size(), p.get())) out.append(buf.data(), n);
  return out;
}

// Function name -> body text of `define ... @name(...) { ... }`.
std::map<std::string, std::string> functions(const std::string& ir) {
  std::map<std::string, std::string> f;
  std::istringstream in(ir);
  std::string line, name, body;
  const std::regex def(R"(^define .*@([A-Za-z0-9_]+)\()");
  std::smatch m;
  while (std::getline(in, line)) {
    if (std::regex_search(line, m, def)) {
      name = m[1];
      body = line + "\n";
    } else if (!name.empty()) {
      body += line + "\n";
      if (line == "}") {
        f[name] = body;
        name.clear();
      }
    }
  }
  return f;
}

class IrWidth : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    const std::string cmd =
        std::string(NAVION_CLANG) +
        " -std=c++20 -O1 -Xclang -disable-llvm-passes -S -emit-llvm -o - -I" +
        NAVION_TYPES_INCLUDE + " " + NAVION_IR_KERNEL + " | sed -e 's/-n8:16:32:64//' | " +
        NAVION_OPT + " -S -passes='inline,function(sroa,early-cse,instcombine,simplifycfg)' 2>&1";
    ir_ = run(cmd);
    fns_ = functions(ir_);
  }
  static std::string ir_;
  static std::map<std::string, std::string> fns_;

  const std::string& body(const std::string& fn) {
    static const std::string none;
    auto it = fns_.find(fn);
    EXPECT_NE(it, fns_.end()) << "no function " << fn << " in the IR:\n" << ir_.substr(0, 2000);
    return it == fns_.end() ? none : it->second;
  }
};
std::string IrWidth::ir_;
std::map<std::string, std::string> IrWidth::fns_;

bool has(const std::string& text, const std::string& pattern) {
  return std::regex_search(text, std::regex(pattern));
}

TEST_F(IrWidth, TwelveByTwelveIsAnI24Multiply) {
  const std::string& b = body("mul12");
  EXPECT_TRUE(has(b, R"(define.* i24 @mul12\(i12 .*, i12 )")) << b;
  EXPECT_TRUE(has(b, R"(= mul nsw i24 )")) << b;
  EXPECT_FALSE(has(b, R"(mul nsw i(32|64) )")) << b;
}

TEST_F(IrWidth, MixedAddIsAnI13Add) {
  // <12,4,true> + <10,2,false>: max(4, 2 + 1) + 1 integer and 8 fraction bits.
  const std::string& b = body("add_mixed");
  EXPECT_TRUE(has(b, R"(define.* i13 @add_mixed\(i12 .*, i10 )")) << b;
  EXPECT_TRUE(has(b, R"(= add nsw i13 )")) << b;
}

TEST_F(IrWidth, SixtyFourBySixtyFourIsAnI128Multiply) {
  const std::string& b = body("mul64");
  EXPECT_TRUE(has(b, R"(= mul nsw i128 )")) << b;
}

TEST_F(IrWidth, MacKeepsItsWidths) {
  const std::string& b = body("mac_sat");
  EXPECT_TRUE(has(b, R"(mul nsw i24 )")) << b;
  EXPECT_TRUE(has(b, R"(add nsw i25 )")) << b;  // <16,6> + <24,8>: 9 + 16 bits
  EXPECT_TRUE(has(b, R"(define.* i16 @mac_sat\()")) << b;
  // Only LLVM intrinsics (smin/smax of the saturation) may remain as calls,
  // and no stack slot.
  EXPECT_FALSE(has(b, R"(call (?!.*@llvm\.))")) << "the types must inline completely:\n" << b;
  EXPECT_FALSE(has(b, R"(= alloca )")) << b;
}

}  // namespace
