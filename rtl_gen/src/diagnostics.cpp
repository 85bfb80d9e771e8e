#include "diagnostics.h"

#include <fstream>
#include <regex>
#include <vector>

#include <llvm/Demangle/Demangle.h>
#include <llvm/IR/DebugInfoMetadata.h>
#include <llvm/IR/DebugLoc.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/InstIterator.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/IntrinsicInst.h>

namespace rtlgen {

// The label written before a loop statement at `line` of `path`:
// "rows: for (...)" on the line, or "rows:" alone on a line above (pragma
// macros, comments and blank lines in between are skipped).
std::string sourceLabel(const std::string& path, unsigned line) {
  std::ifstream in(path);
  if (!in || line == 0) return "";
  std::vector<std::string> lines;
  std::string l;
  while (lines.size() < line && std::getline(in, l)) lines.push_back(l);
  if (lines.size() < line) return "";
  static const std::regex inlineLabel(
      R"(^\s*([A-Za-z_]\w*)\s*:(?!:)\s*(NAVION_\w+(\([^)]*\))?\s*)*(for|while|do)\b)");
  static const std::regex aloneLabel(R"(^\s*([A-Za-z_]\w*)\s*:\s*(//.*)?$)");
  static const std::regex skippable(
      R"(^\s*((NAVION_\w+(\([^)]*\))?\s*(//.*)?|#\s*pragma.*|//.*|_Pragma.*)\s*)?$)");
  std::smatch m;
  if (std::regex_search(lines[line - 1], m, inlineLabel)) return m[1];
  for (int k = int(line) - 2; k >= 0 && k >= int(line) - 6; --k) {
    if (std::regex_match(lines[size_t(k)], m, aloneLabel)) {
      std::string name = m[1];
      if (name == "default" || name == "public" || name == "private" || name == "protected")
        return "";
      return name;
    }
    if (!std::regex_match(lines[size_t(k)], skippable)) return "";
  }
  return "";
}

std::string labelAbove(const llvm::DebugLoc& loc) {
  if (!loc) return "";
  auto* scope = llvm::dyn_cast<llvm::DIScope>(loc.getScope());
  if (!scope) return "";
  std::string path = scope->getFilename().str();
  if (!path.empty() && path[0] != '/' && !scope->getDirectory().empty())
    path = scope->getDirectory().str() + "/" + path;
  return sourceLabel(path, loc.getLine());
}

std::string locationOf(const llvm::DebugLoc& loc) {
  if (!loc) return "<unknown>";
  auto* scope = llvm::cast<llvm::DIScope>(loc.getScope());
  std::string file = scope->getFilename().str();
  return file + ":" + std::to_string(loc.getLine());
}

std::string callerLocationOf(const llvm::Instruction* inst) {
  if (!inst || !inst->getDebugLoc()) return locationOf(inst);
  const llvm::DILocation* at = inst->getDebugLoc().get();
  while (at->getInlinedAt()) at = at->getInlinedAt();
  return at->getFilename().str() + ":" + std::to_string(at->getLine());
}

std::string locationOf(const llvm::Instruction* inst) {
  if (!inst) return "<unknown>";
  if (inst->getDebugLoc()) return locationOf(inst->getDebugLoc());
  // Fall back to the nearest instruction of the block that has a location.
  for (const llvm::Instruction& other : *inst->getParent()) {
    if (other.getDebugLoc() && other.getDebugLoc().getLine() != 0)
      return locationOf(other.getDebugLoc());
  }
  return locationOf(inst->getFunction());
}

std::string locationOf(const llvm::Function* fn) {
  if (fn) {
    if (const llvm::DISubprogram* sp = fn->getSubprogram()) {
      return sp->getFilename().str() + ":" + std::to_string(sp->getLine());
    }
  }
  return "<unknown>";
}

std::string sourceName(const llvm::Function* fn) {
  if (const llvm::DISubprogram* sp = fn->getSubprogram()) {
    if (!sp->getName().empty()) return sp->getName().str();
  }
  std::string demangled = llvm::demangle(fn->getName().str());
  auto paren = demangled.find('(');
  return paren == std::string::npos ? demangled : demangled.substr(0, paren);
}

std::string sourceName(const llvm::Value* value) {
  if (auto* arg = llvm::dyn_cast<llvm::Argument>(value)) {
    if (const llvm::DISubprogram* sp = arg->getParent()->getSubprogram()) {
      for (const llvm::DINode* node : sp->getRetainedNodes()) {
        if (auto* var = llvm::dyn_cast<llvm::DILocalVariable>(node)) {
          if (var->getArg() == arg->getArgNo() + 1) return var->getName().str();
        }
      }
    }
  }
  if (auto* gv = llvm::dyn_cast<llvm::GlobalVariable>(value)) {
    llvm::SmallVector<llvm::DIGlobalVariableExpression*, 1> exprs;
    gv->getDebugInfo(exprs);
    for (auto* e : exprs) {
      if (!e->getVariable()->getName().empty()) return e->getVariable()->getName().str();
    }
    return llvm::demangle(gv->getName().str());
  }
  if (auto* inst = llvm::dyn_cast<llvm::Instruction>(value)) {
    // dbg.declare / dbg.value intrinsics name local variables.
    for (const llvm::Instruction& other : llvm::instructions(*inst->getFunction())) {
      if (auto* dbg = llvm::dyn_cast<llvm::DbgVariableIntrinsic>(&other)) {
        for (llvm::Value* loc : dbg->location_ops()) {
          if (loc == value) return dbg->getVariable()->getName().str();
        }
      }
    }
  }
  if (value->hasName()) return value->getName().str();
  return "";
}

std::string formatError(const std::string& location, const std::string& sentence) {
  return location + ": error: " + sentence;
}

void fail(const std::string& location, const std::string& sentence) {
  throw CompileError(formatError(location, sentence));
}

void fail(const llvm::Instruction* inst, const std::string& sentence) {
  fail(locationOf(inst), sentence);
}

}  // namespace rtlgen
