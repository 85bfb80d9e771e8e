// rtl_gen: compiles one C++ kernel into a Verilog module and a C++ wrapper.
//   rtl_gen --name NAME --top FUNCTION --out DIR [--clock-ns NS] [-I DIR]...
//           [--include-path=DIR:DIR...] [-D MACRO]... [--depfile FILE] [--emit-ir FILE]
//           [--passes=P,P...] [--print-after=P|all]... SOURCE...
//   rtl_gen --list-passes
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include <llvm/IR/LLVMContext.h>
#include <llvm/Support/raw_ostream.h>

#include "diagnostics.h"
#include "kernel_compiler.h"
#include "pass_registry.h"

namespace {

void usage() {
  std::cerr
      << "usage: rtl_gen --name NAME --top FUNCTION --out DIR [--clock-ns NS] [-I DIR]... [-D "
         "MACRO]...\n"
         "               [--depfile FILE] [--emit-ir FILE] [--no-share] [--no-share-registers]\n"
         "               [--no-share-memories] [--keep-const-mul]\n"
         "               [--fp64-units add=N,mul=N,div=N,sqrt=N] [--dual-port PORT[,PORT]...]\n"
         "               [--fp64-copies N] [--passes=P,P...] [--print-after=P|all]... SOURCE...\n"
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
         "  --list-passes  the registered passes, what each needs and gives, and the default "
         "pipeline\n";
}

}  // namespace

int main(int argc, char** argv) {
  rtlgen::FrontendOptions fe;
  rtlgen::KernelOptions ko;
  std::string outDir, irFile;
  rtlgen::PassRunOptions run;
  std::vector<std::string> args(argv + 1, argv + argc);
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
      if (!end || *end || ko.delay.clockNs <= 0) {
        std::cerr << "rtl_gen: error: --clock-ns wants a positive number, got '" << v << "'\n";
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
    else if (a == "--depfile")
      fe.depFile = value("a file");
    else if (a == "--emit-ir")
      irFile = value("a file");
    else if (a == "--no-share")
      ko.shareUnits = false;
    else if (a == "--no-share-registers")
      ko.shareRegisters = false;
    else if (a == "--no-share-memories")
      ko.shareMemories = false;
    else if (a == "--keep-const-mul")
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
  if (ko.name.empty() || ko.top.empty() || outDir.empty() || fe.sources.empty()) {
    usage();
    return 2;
  }
  ko.sources = fe.sources;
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
  }
  return 0;
}
