// rtl_gen_cli_fuzz <rtl_gen> <scratch dir> <seconds> [seed]
//
// rtl_gen's command line and kernel sources, fuzzed from outside the process:
// random command lines built from its options (each value drawn from valid,
// boundary and hostile pools: empty, negative, NaN, huge, path-like, long,
// non-ASCII) over random kernel sources (valid kernels, the same mutated
// byte by byte or token by token, truncated, binary, empty, missing, a
// directory). Each case runs rtl_gen as a child process with a time limit and
// is classified as
//   ok        exit 0 with Verilog in --out, or exit 1/2 with an "error:" line;
//   crash     killed by a signal, or exit 3 (an internal LLVM failure);
//   hang      no exit within the limit;
//   sanitizer an AddressSanitizer / UndefinedBehaviorSanitizer report;
//   lie       exit 0 without the Verilog, or a failure with no "error:" line;
//   stray     a file written outside --out (beside --depfile / --emit-ir);
//   flood     more than 1 MiB on stderr.
// It runs until the time budget is spent, prints the seed (a second run with
// it draws the same cases), the outcome table and, for every case that is
// not ok, its command line (sources kept in the scratch directory);
// NAVION_FUZZ_VERBOSE=1 prints every case's outcome and first stderr line.
// Exit 1 if any case is not ok.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <random>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include <fcntl.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

namespace fs = std::filesystem;
using Rng = std::mt19937_64;

constexpr int kTimeLimitS = 60;
constexpr std::size_t kFloodBytes = 1u << 20;

// Kernels that compile (top k), the material the mutations start from.
const char* const kKernels[] = {
    "int k(int a, int b) { return a + b; }\n",
    "int k(const int x[16]) {\n  int s = 0;\n  for (int i = 0; i < 16; ++i) s += x[i] * i;\n"
    "  return s;\n}\n",
    "static int buf[64];\nvoid k(int i, int v) { buf[i & 63] = v; }\n"
    "int k2(int i) { return buf[i & 63]; }\n",
    "unsigned k(unsigned a, unsigned b) {\n  while (b) { unsigned t = a % b; a = b; b = t; }\n"
    "  return a;\n}\n",
    "double k(double a, double b) { return a * b + a / (b + 1.0); }\n",
    "#include <cstdint>\nstd::uint8_t k(std::uint8_t p[4][4]) {\n  std::uint8_t m = 0;\n"
    "  for (int r = 0; r < 4; ++r)\n    for (int c = 0; c < 4; ++c) m = p[r][c] > m ? p[r][c] : "
    "m;\n"
    "  return m;\n}\n",
    "struct S { int a; short b[3]; };\nint k(const S* s) { return s->a + s->b[0] - s->b[2]; }\n",
    "template <int N> int sum(const int* x) { int s = 0; for (int i = 0; i < N; ++i) s += x[i]; "
    "return s; }\nint k(const int x[8]) { return sum<8>(x); }\n",
};
const char* const kTokens[] = {
    "{",    "}",          "(",        ")",         ";",         "[",      "]",         "*",
    "&",    "int",        "void",     "for",       "while (1)", "return", "k",         "static",
    "goto", "0x7fffffff", "1e308",    "/ 0",       "% 0",       "<< 64",  "-",         "::",
    "#if",  "#endif",     "template", "typedef",   "struct",    "union",  "asm(\"\")", "\"",
    "'",    "\\",         "/*",       "*/",        "volatile",  "new",    "delete",    "throw",
    "try",  "...",        "__int128", "_BitInt(9)"};

std::string pick(Rng& rng, const std::vector<std::string>& v) {
  return v[std::uniform_int_distribution<std::size_t>(0, v.size() - 1)(rng)];
}

int below(Rng& rng, int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); }

std::string random_bytes(Rng& rng, int n, bool printable) {
  std::string s;
  for (int i = 0; i < n; ++i)
    s += printable ? static_cast<char>(32 + below(rng, 95)) : static_cast<char>(below(rng, 256));
  return s;
}

// A source: a kernel as is, mutated, or not a kernel at all.
std::string source_text(Rng& rng) {
  std::string s = kKernels[below(rng, std::size(kKernels))];
  const int how = below(rng, 10);
  if (how <= 2) return s;
  if (how == 3) return s.substr(0, below(rng, static_cast<int>(s.size()) + 1));  // truncated
  if (how == 4) return random_bytes(rng, 1 + below(rng, 200), below(rng, 2) == 0);
  if (how == 5) return "";
  const int edits = 1 + below(rng, 4);
  for (int e = 0; e < edits && !s.empty(); ++e) {
    const std::size_t at = std::uniform_int_distribution<std::size_t>(0, s.size() - 1)(rng);
    switch (below(rng, 3)) {
      case 0:
        s[at] = static_cast<char>(32 + below(rng, 95));
        break;
      case 1:
        s.insert(at, std::string(" ") + kTokens[below(rng, std::size(kTokens))] + " ");
        break;
      default:
        s.erase(at, 1 + below(rng, 8));
        break;
    }
  }
  return s;
}

std::vector<std::string> value_pool(const std::string& opt) {
  std::vector<std::string> common = {"",
                                     "-1",
                                     "0",
                                     "nan",
                                     "1e309",
                                     "--name",
                                     "x y",
                                     "\xc3\xa9",
                                     "../up",
                                     "/",
                                     "99999999999999999999"};
  std::vector<std::string> v;
  if (opt == "--name")
    v = {"m", "k", "module", "begin", "9lives", "a-b", "a/b", "_", std::string(200, 'n'), "m\n"};
  else if (opt == "--top")
    v = {"k", "k2", "main", "sum<8>", "K", "k(int)", "operator+", std::string(300, 't')};
  else if (opt == "--clock-ns")
    v = {"10", "2.5", "0.05", "1e6", "1e-300", "inf", "-inf", "10x", "0x10", "1,5"};
  else if (opt == "--fp64-units")
    v = {"add=2,mul=2,div=1,sqrt=1", "add=0",  "mul=-1", "add=2,add=3", "foo=1", "add=", "=",
         "add=99999999999",          "add=1,", ",",      "div=1;sqrt=1"};
  else if (opt == "--fp64-copies")
    v = {"1", "8", "9", "0", "-3", "two", "4.5"};
  else if (opt == "--max-memory-bits")
    v = {"32", "268435456", "1", "0", "-5", "1e9", "18446744073709551616"};
  else if (opt == "--dual-port")
    v = {"x", "sys_h,sys_e", "buf", ",", "x,,y", "no_such_port"};
  else if (opt == "--print-after")
    v = {"all", "cdfg", "schedule", "nothing", ""};
  else if (opt == "--clang-arg")
    v = {"-DN=8",
         "-std=c99",
         "-O3",
         "-Werror",
         "-fsyntax-only",
         "-o",
         "-E",
         "-x",
         "c",
         "-c",
         "--version",
         "-Wno-everything",
         "-include/dev/null",
         "-I/nonexistent"};
  else if (opt == "-I" || opt == "--include-path")
    v = {".", "/nonexistent", "/dev/null", "/usr/include"};
  else if (opt == "-D")
    v = {"N=8", "k=main", "X", "=", "int=char"};
  v.insert(v.end(), common.begin(), common.end());
  return v;
}

struct Case {
  std::vector<std::string> args;  // after argv[0]
  fs::path dir, out;
  std::vector<fs::path> allowed;  // files the command line names as outputs
};

Case make_case(Rng& rng, const fs::path& dir) {
  Case c;
  c.dir = dir;
  c.out = dir / "out";
  fs::create_directories(dir / "cwd");
  const std::vector<std::string> opts = {"--name",
                                         "--top",
                                         "--clock-ns",
                                         "--fp64-units",
                                         "--fp64-copies",
                                         "--max-memory-bits",
                                         "--dual-port",
                                         "--print-after",
                                         "--clang-arg",
                                         "-I",
                                         "--include-path",
                                         "-D",
                                         "--no-share",
                                         "--no-share-registers",
                                         "--no-share-memories",
                                         "--keep-const-mul",
                                         "--passes",
                                         "--list-passes",
                                         "--help",
                                         "--depfile",
                                         "--emit-ir",
                                         "--bogus",
                                         "-",
                                         "--"};
  const bool usual = below(rng, 3) != 0;  // most cases carry the required options
  if (usual) {
    c.args = {"--name", below(rng, 4) ? "m" : pick(rng, value_pool("--name")), "--top",
              below(rng, 4) ? "k" : pick(rng, value_pool("--top"))};
  }
  if (below(rng, 8) != 0) {
    c.args.push_back("--out");
    c.args.push_back(c.out.string());
  }
  const int extra = below(rng, 5);
  for (int i = 0; i < extra; ++i) {
    const std::string o = pick(rng, opts);
    if (o == "--depfile" || o == "--emit-ir") {
      const fs::path f = dir / (o.substr(2) + std::to_string(i));
      c.allowed.push_back(f);
      c.args.push_back(o);
      c.args.push_back(f.string());
    } else if (o == "--passes") {
      c.args.push_back("--passes=" + pick(rng, {"", "cdfg", "nope", "cdfg,cdfg", ",", "wrapper"}));
    } else if (o.rfind("--no-", 0) == 0 || o == "--keep-const-mul" || o == "--list-passes" ||
               o == "--help" || o == "--bogus" || o == "-" || o == "--") {
      c.args.push_back(o);
    } else {
      // Half the time one of the pool's first two (usually valid) values, so
      // that many cases get past the command line into the compiler.
      const std::vector<std::string> pool = value_pool(o);
      const std::string v = below(rng, 2) ? pool[below(rng, 2)] : pick(rng, pool);
      if (below(rng, 4) == 0 && o.rfind("--", 0) == 0) {
        c.args.push_back(o + "=" + v);  // the --opt=value spelling
      } else {
        c.args.push_back(o);
        if (below(rng, 10) != 0) c.args.push_back(v);  // sometimes the value is missing
      }
    }
  }
  const int sources = below(rng, 4) == 0 ? below(rng, 3) : 1;
  for (int s = 0; s < sources + (usual ? 0 : 1); ++s) {
    const int kind = below(rng, 12);
    fs::path p;
    if (kind == 0) {
      p = dir / "missing.cpp";
    } else if (kind == 1) {
      p = dir / "cwd";  // a directory
    } else {
      const char* ext[] = {".cpp", ".c", ".cc", ".txt", ".h", ".cpp"};
      p = dir / ("src" + std::to_string(s) + ext[below(rng, 6)]);
      std::ofstream(p, std::ios::binary) << source_text(rng);
    }
    c.args.push_back(p.string());
  }
  // Options in any order; now and then the words themselves shuffled (values
  // taken as sources, options as values).
  if (below(rng, 10) == 0) std::shuffle(c.args.begin(), c.args.end(), rng);
  return c;
}

struct Result {
  Result(std::string o, std::string d, int rc = -1, std::string line = "")
      : outcome(std::move(o)), detail(std::move(d)), exit_code(rc), first_line(std::move(line)) {}
  std::string outcome, detail;
  int exit_code;
  std::string first_line;  // of stderr
};

// Runs the case; stderr to dir/stderr.
Result run_case(const std::string& rtl_gen, const Case& c) {
  const fs::path err = c.dir / "stderr";
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::chdir((c.dir / "cwd").c_str());
    const int null = ::open("/dev/null", O_WRONLY);
    const int e = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    ::dup2(null, 1);
    ::dup2(e, 2);
    std::vector<std::string> a = c.args;
    std::vector<char*> argv;
    std::string prog = rtl_gen;
    argv.push_back(prog.data());
    for (std::string& s : a) argv.push_back(s.data());
    argv.push_back(nullptr);
    ::execv(prog.c_str(), argv.data());
    ::_exit(127);
  }
  int status = 0;
  const auto t0 = std::chrono::steady_clock::now();
  bool hung = false;
  while (::waitpid(pid, &status, WNOHANG) == 0) {
    if (std::chrono::steady_clock::now() - t0 > std::chrono::seconds(kTimeLimitS)) {
      ::kill(pid, SIGKILL);
      ::waitpid(pid, &status, 0);
      hung = true;
      break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  std::string text;
  {
    std::ifstream in(err, std::ios::binary);
    text.assign(std::istreambuf_iterator<char>(in), {});
  }
  if (hung) return {"hang", "no exit within " + std::to_string(kTimeLimitS) + " s"};
  if (WIFSIGNALED(status)) return {"crash", "killed by signal " + std::to_string(WTERMSIG(status))};
  const int rc = WEXITSTATUS(status);
  if (text.find("AddressSanitizer") != std::string::npos ||
      text.find("runtime error:") != std::string::npos ||
      text.find("LeakSanitizer") != std::string::npos)
    return {"sanitizer", text.substr(0, 400)};
  if (rc == 127) return {"crash", "could not start rtl_gen"};
  if (rc != 0 && rc != 1 && rc != 2)
    return {"crash", "exit " + std::to_string(rc) + ": " + text.substr(0, 300)};
  if (text.size() > kFloodBytes) return {"flood", std::to_string(text.size()) + " bytes on stderr"};
  // Nothing beside out/, cwd/, the sources, stderr and the named outputs.
  for (const auto& e : fs::recursive_directory_iterator(c.dir / "cwd"))
    return {"stray", "wrote " + e.path().string()};
  for (const auto& e : fs::directory_iterator(c.dir)) {
    const std::string n = e.path().filename().string();
    if (n == "out" || n == "cwd" || n == "stderr" || n.rfind("src", 0) == 0) continue;
    if (std::find(c.allowed.begin(), c.allowed.end(), e.path()) != c.allowed.end()) continue;
    return {"stray", "wrote " + e.path().string()};
  }
  const bool listing = std::find(c.args.begin(), c.args.end(), "--list-passes") != c.args.end() ||
                       std::find(c.args.begin(), c.args.end(), "--help") != c.args.end();
  if (rc == 0 && !listing) {
    bool verilog = false;
    if (fs::is_directory(c.out))
      for (const auto& e : fs::directory_iterator(c.out)) verilog |= e.path().extension() == ".v";
    if (!verilog) return {"lie", "exit 0 and no Verilog in --out"};
  }
  if (rc != 0 && text.find("error") == std::string::npos)
    return {"lie",
            "exit " + std::to_string(rc) + " without an error message: " + text.substr(0, 200)};
  return {"ok", "", rc, text.substr(0, std::min(text.find('\n'), std::size_t{160}))};
}

std::string quoted(const std::vector<std::string>& args) {
  std::string s;
  for (const std::string& a : args) {
    std::string q = "'";
    for (char ch : a) q += ch == '\'' ? std::string("'\\''") : std::string(1, ch);
    s += " " + q + "'";
  }
  return s;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 4) {
    std::fprintf(stderr, "usage: rtl_gen_cli_fuzz RTL_GEN SCRATCH SECONDS [SEED]\n");
    return 2;
  }
  const std::string rtl_gen = fs::absolute(argv[1]).string();  // the cases run elsewhere
  const fs::path scratch = fs::path(argv[2]) / ("rtl_gen_cli_fuzz_" + std::to_string(::getpid()));
  double seconds = std::atof(argv[3]);
  if (const char* env = std::getenv("NAVION_FUZZ_SECONDS")) seconds = std::atof(env);
  std::uint64_t seed = argc > 4 ? std::strtoull(argv[4], nullptr, 10) : std::random_device{}();
  if (const char* env = std::getenv("NAVION_FUZZ_SEED")) seed = std::strtoull(env, nullptr, 10);
  std::printf("rtl_gen_cli_fuzz: seed %llu, %.0f s (NAVION_FUZZ_SEED=%llu reproduces)\n",
              static_cast<unsigned long long>(seed), seconds,
              static_cast<unsigned long long>(seed));
  fs::remove_all(scratch);
  const bool verbose = std::getenv("NAVION_FUZZ_VERBOSE") != nullptr;  // every case's outcome
  Rng rng(seed);
  std::map<std::string, int> outcomes;
  std::map<int, int> exits;  // of the ok cases: 0 compiled, 1 refused kernel, 2 command line
  int bad = 0, n = 0;
  const auto t0 = std::chrono::steady_clock::now();
  while (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() < seconds) {
    const fs::path dir = scratch / ("case" + std::to_string(n));
    const Case c = make_case(rng, dir);
    const Result r = run_case(rtl_gen, c);
    ++outcomes[r.outcome];
    if (r.outcome == "ok") ++exits[r.exit_code];
    if (verbose)
      std::printf("case %d: %s exit %d: %s\n", n - 1, r.outcome.c_str(), r.exit_code,
                  r.first_line.c_str());
    ++n;
    if (r.outcome != "ok") {
      ++bad;
      std::printf("case %d: %s: %s\n  rtl_gen%s\n  (sources in %s)\n", n - 1, r.outcome.c_str(),
                  r.detail.c_str(), quoted(c.args).c_str(), dir.c_str());
    } else {
      fs::remove_all(dir);
    }
  }
  std::printf("%d cases:", n);
  for (const auto& [k, v] : outcomes) std::printf(" %s %d", k.c_str(), v);
  std::printf(" (ok by exit status:");
  for (const auto& [k, v] : exits) std::printf(" %d: %d", k, v);
  std::printf(")\n");
  if (bad == 0) fs::remove_all(scratch);
  if (n == 0) {
    std::printf("no case ran\n");
    return 1;
  }
  return bad == 0 ? 0 : 1;
}
