// Modulo scheduling of innermost loops marked pipeline(II)
// (`#pragma clang loop pipeline_initiation_interval(N)`, metadata
// llvm.loop.pipeline.initiationinterval).
//
// The loop body (all blocks of an innermost loop with one latch that is also
// its only exiting block) is if-converted: every block gets a predicate, the
// phis of merge blocks become multiplexers, stores and port reads are
// enabled by their block's predicate. One iteration is then scheduled as a
// straight line of operations at cycle offsets 0..depth-1 (with the same
// chaining rules as the list scheduler), a new iteration starting every II
// cycles. Constraints:
//   - resources: a modulo reservation table per memory port (one
//     read/write port per bank, or one read plus one write port for an
//     internal RAM the loop both reads and writes); two accesses of blocks
//     that never execute in the same iteration may share a slot at the same
//     offset;
//   - recurrences through the header phis: the next iteration's value must
//     be ready when that iteration reads it (a phi may be read late, at its
//     own offset, so pure shift registers cost nothing);
//   - recurrences through memory: a store of one iteration and an access to
//     the same bank in the next one stay ordered (no independence proof is
//     attempted: indices are not analysed);
//   - early exit: stores, port reads and values captured for use after the
//     loop happen no earlier than the exit decision of the previous
//     iteration, so nothing of an iteration that must not run is committed.
// The hardware is a stage-valid shift register: an iteration enters every II
// cycles while the loop runs, the exit condition kills the younger
// iterations, and the FSM leaves once the last valid iteration drains.
#pragma once

#include <cstdint>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "cdfg.h"
#include "delay_model.h"
#include "memory_lowering.h"

namespace llvm {
class Loop;
class MDNode;
class PHINode;
}  // namespace llvm

namespace rtlgen {

struct CycleNs {
  int cycle = 0;
  double ns = 0;
};

struct LoopPipeline {
  // What was asked and what came of it.
  std::string name;      // the loop label in the source, or "" when it has none
  std::string location;  // file:line of the loop
  int iiRequested = 0;
  int iiAchieved = 0;  // 0: not pipelined (fallback to the list schedule)
  int resMII = 0;
  int recMII = 0;
  int depth = 0;           // cycles of one iteration
  int64_t tripCount = -1;  // -1: not known at compile time
  std::string reason;      // why iiAchieved > iiRequested, or why not pipelined

  // Structure (CDFG block indices).
  int header = -1;
  int latch = -1;
  int exitBlock = -1;
  bool exitOnTrue = true;  // the latch's condition true leaves the loop
  // Loops that leave from more than one place (break, return): every edge
  // out of the loop, in block order. Empty when the latch is the only exit
  // (exitBlock / exitOnTrue above describe it then). Each iteration decides
  // at offset exitAt whether it leaves and by which edge; the edge
  // conditions include their blocks' predicates, so at most one holds.
  struct Exit {
    int from = -1;  // exiting block (in the loop)
    int to = -1;    // target block (after the loop)
  };
  std::vector<Exit> exits;
  std::vector<int> blocks;           // body blocks, topological order, header first
  std::set<unsigned> dualPortBanks;  // internal RAMs given a read and a write port
  // NAVION_INDEPENDENT (llvm.loop.parallel_accesses, these access groups): no
  // memory access of the loop depends on another iteration's, so the store of
  // one iteration and the next iteration's access to the same bank are not
  // ordered. The promise covers every access of the loop body, whether or not
  // it still carries one of the groups (LLVM's passes drop them from the loads
  // and stores they rebuild).
  std::set<const llvm::MDNode*> parallelGroups;
  // Body blocks that run in an iteration exactly when a dominating block
  // does (they post-dominate it): block -> that block (the header included).
  // They share its predicate; the others' predicates wait for their edges.
  std::map<int, int> samePredicate;

  // Schedule, offsets within one iteration. Ops are in Schedule::blocks
  // (OpSchedule::state / endState are offsets, not states).
  std::map<const llvm::PHINode*, CycleNs>
      phiReady;  // header phis: read offset; merge phis: mux output
  std::map<const llvm::PHINode*, int>
      phiWrite;                      // header phis: offset of the write for the next iteration
  std::map<int, CycleNs> predReady;  // body block -> its predicate
  std::map<const llvm::Value*, int>
      captureAt;   // values used after the loop -> offset of the capture
  int exitAt = 0;  // offset of the exit decision

  bool contains(int block) const;
};

struct Schedule;
struct BlockSchedule;

// Finds the innermost loops with a pipeline request, tries to modulo-schedule
// each one and, on success, replaces the list schedule of its blocks. Loops
// that cannot be pipelined keep the list schedule and carry the reason.
std::vector<LoopPipeline> pipelineLoops(const Cdfg& cdfg, const MemoryMap& memories,
                                        const DelayModel& model, Schedule& schedule);

// The smallest II the resources allow: memory ports, the binary64 unit
// limits (unit_limits.h), and the latency of a binary64 divider or square
// root in the loop (each its own unit). Exposed for tests.
int resourceMII(const Cdfg& cdfg, const LoopPipeline& loop, const MemoryMap& memories,
                std::string* why = nullptr, const DelayModel& model = DelayModel{});

// file:line: note: ... lines for the report on stderr.
std::string loopNote(const LoopPipeline& loop);

// The II a loop's metadata asks for (NAVION_PIPELINE(N)); 0 for
// NAVION_PIPELINE_OFF; none when it asks for nothing.
std::optional<int> pipelineRequest(const llvm::Loop* loop);

}  // namespace rtlgen
