// rtl_gen: compiles one C++ kernel into a Verilog module and a C++ wrapper.
//   rtl_gen --name NAME --top FUNCTION --out DIR [--clock-ns NS] [-I DIR]...
//           [--include-path=DIR:DIR...] [-D MACRO]... [--depfile FILE] [--emit-ir FILE]
//           [--passes=P,P...] [--print-after=P|all]... [--clang-arg ARG]...
//           [--max-memory-bits N] SOURCE...
//   rtl_gen --list-passes
// Exit status: 0 done, 1 the kernel cannot be compiled, 2 a bad command line
// or pass list, 3 an internal failure (out of memory, an LLVM fatal error).
#include <chrono>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <llvm/IR/LLVMContext.h>
#include <llvm/Support/ErrorHandling.h>
#include <llvm/Support/raw_ostream.h>

#include "diagnostics.h"
#include "kernel_compiler.h"
#include "naming.h"
#include "pass_registry.h"

namespace {

void usage() {
  std::cerr
      << "usage: rtl_gen --name NAME --top FUNCTION --out DIR [--clock-ns NS] [-I DIR]... [-D "
         "MACRO]...\n"
         "               [--depfile FILE] [--emit-ir FILE] [--no-share] [--no-share-registers]\n"
         "               [--no-share-memories] [--keep-const-mul] [--no-inline-min-size N]\n"
         "               [--fp64-units add=N,mul=N,div=N,sqrt=N] [--dual-port PORT[,PORT]...]\n"
         "               [--fp64-copies N] [--clock-gate] [--passes=P,P...] "
         "[--print-after=P|all]...\n"
         "               SOURCE...\n"
         "       rtl_gen --list-passes\n"
         "  --no-share  one operator library unit per operation (no binding of operations to "
         "shared units)\n"
         "  --no-share-registers  every value its own register (by default values that are never "
         "live\n"
         "               at once share one: pipelined loops' shift registers across loops, the "
         "FSM's\n"
         "               values and phis within and across blocks)\n"
         "  --no-share-memories  every local array its own RAM (by default arrays that are never "
         "live\n"
         "               at once share one, of the larger depth)\n"
         "  --keep-const-mul  multiplies by constants stay multipliers (no shift-and-add "
         "lowering)\n"
         "  --no-inline-min-size  a function of at least N IR instructions called from two or "
         "more\n"
         "               sites, with integer parameters and result, is kept as one sub-module "
         "(as\n"
         "               NAVION_NO_INLINE) instead of inlined at each call (default 0: off)\n"
         "  --clock-gate  every sub-module instance (NAVION_NO_INLINE) on its own gated clock, "
         "running\n"
         "               while the instance is reset, started or busy (navion_clock_gate.v): the "
         "same\n"
         "               cycles and bits, less switching, and a Verilated model that evaluates "
         "only\n"
         "               the blocks at work; for ASIC flows (FPGA flows build without it)\n"
         "  --fp64-units  at most N binary64 units of a class; the schedulers keep to it (0: no "
         "limit)\n"
         "  --dual-port  the memory port PORT (its Verilog name, e.g. sys_h) gets a read port and "
         "a\n"
         "               separate write port (PORT_waddr/_we/_wdata), one read and one write per "
         "cycle\n"
         "  --fp64-copies  up to N copies (1-8) of a binary64 divider or square root of a "
         "pipelined loop,\n"
         "               started in turn, so that the loop's II can go below the unit's latency\n"
         "  --passes  run these passes (names from --list-passes) instead of the default pipeline; "
         "the\n"
         "               outputs are written when the list reaches the wrapper\n"
         "  --print-after  print the IR after pass P (after a later pass: what it built, e.g. the "
         "CDFG's\n"
         "               blocks, the schedule's states, the loops' II table); 'all': after every "
         "pass\n"
         "  --time-passes  print each pass's wall time per module (children first) on stderr\n"
         "  --list-passes  the registered passes, what each needs and gives, and the default "
         "pipeline\n"
         "  --clang-arg  one more argument for clang (-std=c99, -DX=1, -Idir, -W...), after "
         "rtl_gen's own\n"
         "  --max-memory-bits  the largest array (RAM or ROM) accepted, in bits (default "
         "268435456)\n"
         "  SOURCE  .c files compile as C17, .cc/.cpp/.cxx/.C/.c++ files as C++20\n";
}

// Limits of --clock-ns: below 50 ps or above 1 ms no operator library figure means anything.
constexpr double kMinClockNs = 0.05;
constexpr double kMaxClockNs = 1e6;
// Longer module names are of no use and near file name limits once suffixed.
constexpr size_t kMaxNameLength = 128;

[[noreturn]] void fatalLlvmError(void*, const char* reason, bool) {
  std::fprintf(stderr, "rtl_gen: error: internal failure in LLVM: %s\n", reason);
  std::_Exit(3);
}

}  // namespace

int main(int argc, char** argv) {
  rtlgen::FrontendOptions fe;
  rtlgen::KernelOptions ko;
  std::string outDir, irFile;
  rtlgen::PassRunOptions run;
  // Every option with a value takes it as the next word or after '='
  // (--clock-ns=10 is --clock-ns 10; --include-path=A:B and --include-path A:B).
  std::vector<std::string> args;
  for (int k = 1; k < argc; ++k) {
    const std::string a = argv[k];
    static const char* const kValued[] = {"--name",
                                          "--top",
                                          "--out",
                                          "--clock-ns",
                                          "--max-memory-bits",
                                          "--depfile",
                                          "--emit-ir",
                                          "--fp64-units",
                                          "--fp64-copies",
                                          "--dual-port",
                                          "--clang-arg",
                                          "--no-inline-min-size"};
    const size_t eq = a.find('=');
    bool split = false;
    if (a.rfind("--", 0) == 0 && eq != std::string::npos)
      for (const char* o : kValued) split |= a.compare(0, eq, o) == 0;
    if (split) {
      args.push_back(a.substr(0, eq));
      args.push_back(a.substr(eq + 1));
    } else if (a == "--include-path" && k + 1 < argc) {
      args.push_back(a + "=" + argv[++k]);
    } else {
      args.push_back(a);
    }
  }
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    auto value = [&](const char* what) -> std::string {
      if (i + 1 >= args.size()) {
        std::cerr << "rtl_gen: error: " << a << " needs " << what << "\n";
        std::exit(2);
      }
      return args[++i];
    };
    if (a == "--name")
      ko.name = value("a module name");
    else if (a == "--top")
      ko.top = value("a function name");
    else if (a == "--out")
      outDir = value("a directory");
    else if (a == "--clock-ns") {
      std::string v = value("a period in ns");
      char* end = nullptr;
      ko.delay.clockNs = std::strtod(v.c_str(), &end);
      if (v.empty() || !end || *end || !std::isfinite(ko.delay.clockNs) ||
          ko.delay.clockNs < kMinClockNs || ko.delay.clockNs > kMaxClockNs) {
        std::cerr << "rtl_gen: error: --clock-ns wants a period from " << kMinClockNs << " to "
                  << kMaxClockNs << " ns, got '" << v << "'\n";
        return 2;
      }
    } else if (a == "-I")
      fe.includeDirs.push_back(value("a directory"));
    else if (a.rfind("-I", 0) == 0)
      fe.includeDirs.push_back(a.substr(2));
    else if (a.rfind("--include-path=", 0) == 0) {
      // Colon-separated include directories (CMake passes a target's include path this way).
      std::string list = a.substr(std::string("--include-path=").size()) + ":";
      for (size_t at = 0, next; (next = list.find(':', at)) != std::string::npos; at = next + 1)
        if (next > at) fe.includeDirs.push_back(list.substr(at, next - at));
    } else if (a == "-D")
      fe.defines.push_back(value("a macro"));
    else if (a.rfind("-D", 0) == 0)
      fe.defines.push_back(a.substr(2));
    else if (a == "--clang-arg")
      fe.extraArgs.push_back(value("an argument for clang"));
    else if (a == "--max-memory-bits") {
      const std::string v = value("a number of bits");
      char* end = nullptr;
      errno = 0;
      const unsigned long long n = std::strtoull(v.c_str(), &end, 10);
      if (v.empty() || v[0] == '-' || !end || *end || errno == ERANGE || n == 0) {
        std::cerr << "rtl_gen: error: --max-memory-bits wants a positive whole number, got '" << v
                  << "'\n";
        return 2;
      }
      ko.maxMemoryBits = n;
    } else if (a == "--depfile")
      fe.depFile = value("a file");
    else if (a == "--emit-ir")
      irFile = value("a file");
    else if (a == "--no-share")
      ko.shareUnits = false;
    else if (a == "--no-share-registers")
      ko.shareRegisters = false;
    else if (a == "--no-share-memories")
      ko.shareMemories = false;
    else if (a == "--clock-gate")
      ko.gateSubmoduleClocks = true;
    else if (a == "--no-inline-min-size") {
      const std::string v = value("a number of IR instructions");
      char* end = nullptr;
      errno = 0;
      const unsigned long n = std::strtoul(v.c_str(), &end, 10);
      if (v.empty() || v[0] == '-' || !end || *end || errno == ERANGE || n > 1000000) {
        std::cerr << "rtl_gen: error: --no-inline-min-size wants a number of instructions from 0 "
                     "to 1000000, got '"
                  << v << "'\n";
        return 2;
      }
      ko.noInlineMinSize = unsigned(n);
    } else if (a == "--keep-const-mul")
      ko.lowerConstantMultiplies = false;
    else if (a == "--fp64-units") {
      std::string v = value("a list CLASS=N,... (add, mul, div, sqrt)"), why;
      if (!rtlgen::parseUnitLimits(v, ko.delay.units, why)) {
        std::cerr << "rtl_gen: error: --fp64-units: " << why << "\n";
        return 2;
      }
    } else if (a == "--fp64-copies") {
      const std::string v = value("a number of copies (1-8)");
      char* end = nullptr;
      const long n = std::strtol(v.c_str(), &end, 10);
      if (!end || *end || n < 1 || n > 8) {
        std::cerr << "rtl_gen: error: --fp64-copies wants a number from 1 to 8, got '" << v
                  << "'\n";
        return 2;
      }
      ko.delay.iterativeCopies = int(n);
    } else if (a == "--dual-port") {
      std::string list = value("a memory port name (or a comma-separated list)") + ",";
      for (size_t at = 0, next; (next = list.find(',', at)) != std::string::npos; at = next + 1)
        if (next > at) ko.dualPorts.push_back(list.substr(at, next - at));
    } else if (a.rfind("--passes=", 0) == 0) {
      try {
        ko.passes = rtlgen::parsePassList(a.substr(std::string("--passes=").size()));
      } catch (const rtlgen::PipelineError& e) {
        std::cerr << e.what() << "\n";
        return 2;
      }
    } else if (a.rfind("--print-after=", 0) == 0) {
      const std::string p = a.substr(std::string("--print-after=").size());
      if (p != "all" && !rtlgen::findPass(p)) {
        std::cerr << "rtl_gen: error: --print-after: unknown pass '" << p
                  << "' (rtl_gen --list-passes names them)\n";
        return 2;
      }
      run.printAfter.push_back(p);
    } else if (a == "--time-passes") {
      run.timePasses = true;
    } else if (a == "--list-passes") {
      rtlgen::listPasses(llvm::outs());
      return 0;
    } else if (a == "--help" || a == "-h") {
      usage();
      return 0;
    } else if (!a.empty() && a[0] == '-') {
      std::cerr << "rtl_gen: error: unknown option '" << a << "'\n";
      usage();
      return 2;
    } else {
      fe.sources.push_back(a);
    }
  }
  for (const auto& [given, what] : {std::pair{ko.name.empty(), "--name NAME (the module name)"},
                                    std::pair{ko.top.empty(), "--top FUNCTION (the top function)"},
                                    std::pair{outDir.empty(), "--out DIR (the output folder)"},
                                    std::pair{fe.sources.empty(), "a kernel SOURCE"}}) {
    if (given) {
      std::cerr << "rtl_gen: error: " << what << " is required (rtl_gen --help)\n";
      return 2;
    }
  }
  // The name becomes the Verilog module, the C++ wrapper's names and the
  // output files' stem: a plain identifier, so nothing lands outside --out.
  if (ko.name.size() > kMaxNameLength || rtlgen::verilogIdentifier(ko.name, "") != ko.name ||
      ko.name.find("__") != std::string::npos) {
    std::cerr << "rtl_gen: error: --name '" << ko.name
              << "' is not a usable module name: it must be a Verilog identifier (letters, digits "
                 "and single '_', not starting with a digit, no Verilog keyword, at most "
              << kMaxNameLength << " characters)\n";
    return 2;
  }
  ko.sources = fe.sources;
  llvm::install_fatal_error_handler(fatalLlvmError);
  fe.depTarget = outDir + "/" + ko.name + ".v";
  try {
    llvm::LLVMContext context;
    const auto started = std::chrono::steady_clock::now();
    rtlgen::KernelResult r = rtlgen::compileKernel(fe, ko, context, run);
    if (!irFile.empty()) std::ofstream(irFile) << r.optimizedIr;
    if (!r.facts.count(rtlgen::kFactWrapper) || !r.facts.count(rtlgen::kFactQor)) {
      std::printf(
          "rtl_gen: %s: %zu passes run; no outputs written (the list does not reach qor-analysis "
          "and wrapper)\n",
          ko.name.c_str(), ko.passes.size());
      return 0;
    }
    rtlgen::writeOutputs(r, ko, outDir);
    const std::chrono::duration<double> compileTime = std::chrono::steady_clock::now() - started;
    rtlgen::writeReport(r, ko, outDir, compileTime.count());
    const rtlgen::ModuleStats& s = r.verilog.stats;
    std::printf(
        "rtl_gen: %s: %d states, %llu register bits, %llu memory bits, %d multipliers, %d "
        "dividers\n",
        ko.name.c_str(), s.states, static_cast<unsigned long long>(s.registerBits),
        static_cast<unsigned long long>(s.memoryBits), s.multipliers, s.dividers);
  } catch (const rtlgen::PipelineError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 2;
  } catch (const rtlgen::CompileError& e) {
    std::fprintf(stderr, "%s\n", e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    std::fprintf(stderr,
                 "rtl_gen: error: out of memory compiling %s (a very large array? see "
                 "--max-memory-bits)\n",
                 ko.top.c_str());
    return 3;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rtl_gen: error: internal failure: %s\n", e.what());
    return 3;
  }
  return 0;
}
