#include "top_function.h"

#include <vector>

#include <llvm/IR/Module.h>

#include "diagnostics.h"

namespace rtlgen {
namespace {

// "k<3>" -> "k"; names without template arguments stay as they are.
std::string withoutTemplateArguments(const std::string& name) {
  const size_t open = name.find('<');
  return open == std::string::npos ? name : name.substr(0, open);
}

std::string listed(const std::vector<llvm::Function*>& fns) {
  std::string s;
  for (const llvm::Function* f : fns) s += (s.empty() ? "'" : ", '") + sourceName(f) + "'";
  return s;
}

}  // namespace

std::string resolveTopFunction(llvm::Module& module, const std::string& name) {
  std::vector<llvm::Function*> bySource, byTemplate;
  bool declared = false;
  llvm::Function* top = nullptr;
  for (llvm::Function& fn : module) {
    const std::string source = sourceName(&fn);
    if (fn.isDeclaration()) {
      declared = declared || source == name || fn.getName() == name;
      continue;
    }
    if (fn.getName() == name) top = &fn;
    if (source == name) bySource.push_back(&fn);
    if (source != name && withoutTemplateArguments(source) == name) byTemplate.push_back(&fn);
  }
  if (!top && bySource.size() > 1) {
    fail(locationOf(bySource[1]),
         "the top function '" + name + "' is overloaded; give it a unique name");
  }
  if (!top && bySource.size() == 1) top = bySource.front();
  if (!top && byTemplate.size() > 1) {
    fail(locationOf(byTemplate[1]), "the top function '" + name + "' is a template with several " +
                                        "instances (" + listed(byTemplate) +
                                        "); name one of them with --top");
  }
  if (!top && byTemplate.size() == 1) top = byTemplate.front();
  if (!top) {
    if (declared) {
      throw CompileError("rtl_gen: error: the top function '" + name +
                         "' is declared but not defined in the kernel sources");
    }
    throw CompileError(
        "rtl_gen: error: the top function '" + name +
        "' is not defined in the kernel sources (a static or inline function that nothing calls, "
        "or a template that is never instantiated, is not compiled at all: define it as an "
        "ordinary function)");
  }
  top->setLinkage(llvm::GlobalValue::ExternalLinkage);
  top->setVisibility(llvm::GlobalValue::DefaultVisibility);
  top->setComdat(nullptr);
  return byTemplate.empty() || top != byTemplate.front() ? name : sourceName(top);
}

}  // namespace rtlgen
