#include "hierarchy.h"

#include <algorithm>
#include <map>

#include <llvm/IR/Constants.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/GlobalVariable.h>
#include <llvm/IR/InstIterator.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/Module.h>

#include "diagnostics.h"
#include "kernel_compiler.h"
#include "shared_functions.h"
#include "stream_ports.h"

namespace rtlgen {

bool isDataflowRegion(const llvm::Function& fn) {
  for (const llvm::Instruction& inst : llvm::instructions(fn))
    if (isDataflowMarker(&inst)) return true;
  return false;
}

std::set<const llvm::Function*> noInlineFunctions(const llvm::Module& module) {
  std::set<const llvm::Function*> out;
  // Kept by --no-inline-min-size (shared_functions.h).
  for (const llvm::Function& fn : module)
    if (fn.hasFnAttribute(kKeepSharedAttr)) out.insert(&fn);
  const llvm::GlobalVariable* ann = module.getGlobalVariable("llvm.global.annotations");
  if (!ann || !ann->hasInitializer()) return out;
  const auto* arr = llvm::dyn_cast<llvm::ConstantArray>(ann->getInitializer());
  if (!arr) return out;
  for (const llvm::Use& u : arr->operands()) {
    const auto* entry = llvm::dyn_cast<llvm::ConstantStruct>(u.get());
    if (!entry || entry->getNumOperands() < 2) continue;
    const auto* fn = llvm::dyn_cast<llvm::Function>(entry->getOperand(0)->stripPointerCasts());
    const auto* str =
        llvm::dyn_cast<llvm::GlobalVariable>(entry->getOperand(1)->stripPointerCasts());
    if (!fn || !str || !str->hasInitializer()) continue;
    const auto* text = llvm::dyn_cast<llvm::ConstantDataArray>(str->getInitializer());
    if (text && text->isCString() && text->getAsCString() == "navion.no_inline") out.insert(fn);
  }
  return out;
}

bool isRtlGenBuiltin(const llvm::Function& fn) {
  const llvm::StringRef n = fn.getName();
  return n == "navion_stream_read" || n == "navion_stream_write" || n == "navion_stream_declare" ||
         n == "navion_dataflow_marker";
}

namespace {

// Whether some instruction may write `v` (a global or an address derived from it).
bool mayWrite(const llvm::Value* v, int depth = 0) {
  if (depth > 16) return true;
  for (const llvm::User* u : v->users()) {
    if (llvm::isa<llvm::LoadInst>(u)) continue;
    if (llvm::isa<llvm::GetElementPtrInst>(u) || llvm::isa<llvm::BitCastInst>(u) ||
        llvm::isa<llvm::ConstantExpr>(u) || llvm::isa<llvm::PHINode>(u) ||
        llvm::isa<llvm::SelectInst>(u)) {
      if (mayWrite(u, depth + 1)) return true;
      continue;
    }
    return true;  // a store, a call, a memcpy/memset, a pointer kept somewhere
  }
  return false;
}

void globalsIn(const llvm::Value* v, const llvm::Instruction* at,
               std::map<const llvm::GlobalVariable*, const llvm::Instruction*>& out) {
  if (auto* g = llvm::dyn_cast<llvm::GlobalVariable>(v)) {
    if (!g->isConstant() && mayWrite(g)) out.emplace(g, at);
    return;
  }
  if (auto* c = llvm::dyn_cast<llvm::ConstantExpr>(v))
    for (const llvm::Use& op : c->operands()) globalsIn(op.get(), at, out);
}

// The written globals `f` uses, and those of the functions it calls: the
// inlined ones always, the kept ones when `throughKept`; each with a use.
void globalsReached(llvm::Function& f, const std::set<const llvm::Function*>& noInline,
                    bool throughKept, std::set<const llvm::Function*>& visited,
                    std::map<const llvm::GlobalVariable*, const llvm::Instruction*>& out) {
  if (!visited.insert(&f).second) return;
  for (llvm::Instruction& inst : llvm::instructions(f)) {
    for (const llvm::Use& op : inst.operands()) globalsIn(op.get(), &inst, out);
    auto* call = llvm::dyn_cast<llvm::CallBase>(&inst);
    llvm::Function* callee = call ? call->getCalledFunction() : nullptr;
    if (!callee || callee->isDeclaration() || callee->isIntrinsic()) continue;
    if (noInline.count(callee) && !throughKept) continue;
    globalsReached(*callee, noInline, throughKept, visited, out);
  }
}

}  // namespace

void checkSharedGlobals(llvm::Function& top, const std::vector<llvm::Function*>& kept) {
  if (kept.empty()) return;
  std::set<const llvm::Function*> noInline = noInlineFunctions(*top.getParent());
  for (llvm::Function* k : kept) noInline.insert(k);
  std::map<const llvm::GlobalVariable*, const llvm::Function*> owner;
  {
    std::set<const llvm::Function*> visited;
    std::map<const llvm::GlobalVariable*, const llvm::Instruction*> mine;
    globalsReached(top, noInline, false, visited, mine);
    for (const auto& [g, at] : mine) owner.emplace(g, &top);
  }
  for (llvm::Function* k : kept) {
    std::set<const llvm::Function*> visited;
    std::map<const llvm::GlobalVariable*, const llvm::Instruction*> mine;
    globalsReached(*k, noInline, true, visited, mine);
    for (const auto& [g, at] : mine) {
      auto [it, fresh] = owner.emplace(g, k);
      if (fresh || it->second == k) continue;
      const std::string other = it->second == &top ? "its caller " + sourceName(&top)
                                                   : "the sub-module " + sourceName(it->second);
      throw CompileError(locationOf(at) + ": error: the global '" + sourceName(g) +
                         "' is used by the NAVION_NO_INLINE function " + sourceName(k) +
                         " and by " + other +
                         "; each module would hold its own copy of it, so pass it to " +
                         sourceName(k) + " as a parameter");
    }
  }
}

std::vector<llvm::Function*> keptCallees(llvm::Module& module, llvm::Function& top) {
  std::vector<llvm::Function*> out;
  std::set<llvm::Function*> seen;
  const std::set<const llvm::Function*> noInline = noInlineFunctions(module);
  const bool region = isDataflowRegion(top);
  std::set<llvm::Function*> visited;
  std::vector<llvm::Function*> stack = {&top};
  while (!stack.empty()) {
    llvm::Function* f = stack.back();
    stack.pop_back();
    if (!visited.insert(f).second) continue;
    std::vector<llvm::Function*> next;
    for (llvm::Instruction& inst : llvm::instructions(*f)) {
      auto* call = llvm::dyn_cast<llvm::CallBase>(&inst);
      llvm::Function* callee = call ? call->getCalledFunction() : nullptr;
      if (!callee || callee->isDeclaration() || callee->isIntrinsic()) continue;
      const bool process =
          f == &top && region && !callee->hasFnAttribute(llvm::Attribute::AlwaysInline);
      if (process || noInline.count(callee)) {
        if (seen.insert(callee).second) out.push_back(callee);
        continue;
      }
      // Inlined into `f`: its kept callees are the top's.
      if (!region) next.push_back(callee);
    }
    // Depth-first in call order.
    for (auto it = next.rbegin(); it != next.rend(); ++it) stack.push_back(*it);
  }
  return out;
}

void addSubmodules(VerilogModule& v, const std::vector<KernelResult>& children) {
  if (children.empty()) return;
  std::string text = "/* verilator lint_off DECLFILENAME */\n";
  std::set<std::string> libs(v.libraryModules.begin(), v.libraryModules.end());
  for (const KernelResult& c : children) {
    text += c.verilog.text + "\n";
    libs.insert(c.verilog.libraryModules.begin(), c.verilog.libraryModules.end());
    const ModuleStats& cs = c.verilog.stats;
    v.stats.states += cs.states;
    v.stats.registerBits += cs.registerBits;
    v.stats.memoryBits += cs.memoryBits;
    v.stats.multipliers += cs.multipliers;
    v.stats.dividers += cs.dividers;
    v.stats.fp64Units += cs.fp64Units;
    v.stats.fp64Operations += cs.fp64Operations;
    v.stats.criticalPathNs = std::max(v.stats.criticalPathNs, cs.criticalPathNs);
  }
  v.text = text + "/* verilator lint_on DECLFILENAME */\n" + v.text;
  v.libraryModules.assign(libs.begin(), libs.end());
}

llvm::Function* findFunction(llvm::Module& module, const std::string& name) {
  std::vector<llvm::Function*> matches;
  for (llvm::Function& fn : module) {
    if (fn.isDeclaration()) continue;
    if (fn.getName() == name) return &fn;
    if (sourceName(&fn) == name) matches.push_back(&fn);
  }
  if (matches.empty()) {
    throw CompileError("rtl_gen: error: the top function '" + name +
                       "' is not defined in the kernel sources");
  }
  if (matches.size() > 1) {
    fail(locationOf(matches[1]),
         "the top function '" + name + "' is overloaded; give it a unique name");
  }
  return matches.front();
}

}  // namespace rtlgen
