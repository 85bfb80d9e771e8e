// QoR figures of one compiled kernel that the compiler itself knows: the
// schedule's latency (the FSM's states along the longest path, per loop
// iteration, and in total where the trip counts are constants), the loops
// with their source labels, operators by kind and width, registers, memories
// and the delay model's critical path. rtl_gen writes them, with the
// module's figures and the scheduler's loop pipelines, as the kernel's one
// report <n>.qor.json (schema in docs/rtl_gen.md); the report tool
// (rtl_gen/qor) adds gate counts (Yosys) and the cycles measured in
// co-simulation to the same file.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "cdfg.h"
#include "scheduler.h"

namespace rtlgen {

struct KernelResult;
struct KernelOptions;

struct QorLoop {
  std::string name;         // the C++ label before the loop, else "loop_<line>"
  std::string location;     // file:line of the loop statement ("" without debug info)
  int depth = 1;            // 1: outermost
  std::string parent;       // name of the enclosing loop ("" at depth 1)
  std::string header;       // LLVM name of the header block
  int blocks = 0;           // basic blocks in the loop, inner loops included
  int iterationStates = 0;  // states along the longest path of one iteration, inner loops once each
  int iterationCycles =
      0;  // the same with inner loops at their trip counts (0: an inner trip count is unknown)
  int iterationMinCycles =
      0;                   // the shortest path of one iteration, inner loops at their trip counts
  uint64_t tripCount = 0;  // header executions per entry (0: not a compile-time constant)
  uint64_t maxTripCount = 0;   // upper bound (0: unknown)
  int initiationInterval = 0;  // achieved II: the schedule's, else iterationStates (not pipelined)
  bool pipelined = false;
  std::optional<uint64_t> cycles;     // cycles per entry of the loop (exact trip counts)
  std::optional<uint64_t> maxCycles;  // with the maximum trip counts
  std::optional<uint64_t> minCycles;  // every iteration along its shortest path (exact trip counts)
};

struct QorOperator {
  std::string kind;  // opKindName
  unsigned width = 0;
  int count = 0;
};

struct QorData {
  int fsmStates = 0;           // all states, idle and done included
  int straightPathStates = 0;  // longest entry-to-return path, every loop taken for one iteration
  std::optional<uint64_t>
      scheduledCycles;  // start to done along the longest path, constant trip counts
                        // (none: data dependent); exact when no branch inside the loops
  std::optional<uint64_t> scheduledMinCycles;  // the same along the shortest path (a lower bound)
  std::optional<uint64_t> scheduledMaxCycles;  // start to done with the maximum trip counts
  std::vector<QorLoop> loops;  // outer loops before their inner loops, in source order
  // Per FSM state (index as in the Verilog: S_IDLE first, S_DONE last), the
  // index in `loops` of the innermost loop holding it, or -1.
  std::vector<int> stateLoops;
  std::vector<QorOperator> operators;  // datapath operators (no wires, control or memory accesses)
  int memoryReads = 0, memoryWrites = 0;  // load/store operations
};

// Needs the IR of `cdfg.function` (call it while the module lives).
QorData analyzeQor(const Cdfg& cdfg, const Schedule& schedule);

// The kernel's report (format "navion-qor-1", docs/rtl_gen.md): the module
// ("module", "top", "clock_ns", "states", "register_bits", "memory_bits",
// units, "critical_path_ns"), "kernel", "latency", "loops" (the loop nests),
// "pipelines" (the scheduler's loop pipelines), "flatten", "state_loops",
// "registers", "operators", "units", "memory_accesses", "memories", and
// "gates"/"measured" left null for the report tool.
std::string reportJson(const KernelResult& result, const KernelOptions& options,
                       double compileSeconds);

// Writes the report to <dir>/<name>.qor.json (through a temporary name
// renamed over it).
void writeReport(const KernelResult& result, const KernelOptions& options, const std::string& dir,
                 double compileSeconds);

// Writes `text` to `path` through a temporary file renamed over it (readers
// never see a partial file); leaves an unchanged file as it is when
// `keepUnchanged`. Throws CompileError when it cannot write.
void writeFileAtomically(const std::string& path, const std::string& text, bool keepUnchanged);

}  // namespace rtlgen
