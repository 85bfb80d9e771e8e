// The registry of every rtl_gen pass and the default pipeline: one list of
// names, in order (kDefaultPipeline in pass_registry.cpp). compileModule runs
// it; `rtl_gen --passes=` runs another list, `--print-after=` shows what a
// pass produced, `--list-passes` prints the table below.
#pragma once

#include <string>
#include <vector>

#include "diagnostics.h"
#include "pass.h"

namespace llvm {
class raw_ostream;
}

namespace rtlgen {

// A pass list that cannot run: an unknown name, or a pass whose required
// fact no earlier pass established (rtl_gen exits with status 2).
class PipelineError : public CompileError {
 public:
  explicit PipelineError(const std::string& formatted) : CompileError(formatted) {}
};

// Every registered pass, in the order of the default pipeline.
const std::vector<Pass>& passRegistry();

// The pass named `name`, or nullptr.
const Pass* findPass(const std::string& name);

// The default pipeline: pass names, in order (a name may appear twice).
const std::vector<std::string>& defaultPipeline();
// The pipeline of a dataflow region (dataflow_region.h).
const std::vector<std::string>& dataflowPipeline();

// "a,b,c" -> {"a", "b", "c"}; throws PipelineError naming an unknown pass.
std::vector<std::string> parsePassList(const std::string& list);

// Runs one pass: throws PipelineError when a fact it needs is missing.
void runPass(const Pass& pass, CompileState& state);

// Runs `names` in order, printing after the passes `options` names.
void runPasses(CompileState& state, const std::vector<std::string>& names,
               const PassRunOptions& options = {});

// What `pass` produced in `state`: the top function's IR after an IR pass,
// the pass's own dump after a later one.
void printAfterPass(const Pass& pass, const CompileState& state, llvm::raw_ostream& os);

// The --list-passes table: name, needs, gives, description.
void listPasses(llvm::raw_ostream& os);

}  // namespace rtlgen
