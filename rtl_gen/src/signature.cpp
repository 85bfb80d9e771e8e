#include "signature.h"

#include <fstream>
#include <regex>

#include <llvm/BinaryFormat/Dwarf.h>
#include <llvm/Demangle/Demangle.h>
#include <llvm/IR/DebugInfoMetadata.h>
#include <llvm/IR/Function.h>
#include <llvm/Support/FileSystem.h>
#include <llvm/Support/Path.h>

#include "diagnostics.h"
#include "naming.h"

namespace rtlgen {
namespace {

std::string qualified(const llvm::DIScope* scope, const std::string& name) {
  std::string q = name;
  for (const llvm::DIScope* s = scope; s; s = s->getScope()) {
    if (auto* ns = llvm::dyn_cast<llvm::DINamespace>(s)) {
      if (!ns->getName().empty()) q = ns->getName().str() + "::" + q;
    } else if (auto* ct = llvm::dyn_cast<llvm::DICompositeType>(s)) {
      q = ct->getName().str() + "::" + q;
    } else {
      break;
    }
  }
  return q;
}

// Spells a debug-info type as C++ (id<> keeps declarators simple).
std::string spell(const llvm::DIType* t, unsigned irWidth) {
  if (!t) return "void";
  if (auto* b = llvm::dyn_cast<llvm::DIBasicType>(t)) {
    std::string n = b->getName().str();
    if (n.find("_BitInt") != std::string::npos) n += "(" + std::to_string(irWidth) + ")";
    return n;
  }
  if (auto* d = llvm::dyn_cast<llvm::DIDerivedType>(t)) {
    switch (d->getTag()) {
      case llvm::dwarf::DW_TAG_typedef:
        return qualified(d->getScope(), d->getName().str());
      case llvm::dwarf::DW_TAG_const_type:
        return spell(d->getBaseType(), irWidth) + " const";
      case llvm::dwarf::DW_TAG_volatile_type:
        return spell(d->getBaseType(), irWidth) + " volatile";
      case llvm::dwarf::DW_TAG_pointer_type:
        return "navion::rtl::id<" + spell(d->getBaseType(), irWidth) + ">*";
      case llvm::dwarf::DW_TAG_reference_type:
        return "navion::rtl::id<" + spell(d->getBaseType(), irWidth) + ">&";
      default:
        return spell(d->getBaseType(), irWidth);
    }
  }
  if (auto* c = llvm::dyn_cast<llvm::DICompositeType>(t)) {
    if (c->getTag() == llvm::dwarf::DW_TAG_array_type) {
      std::string dims;
      for (const llvm::DINode* e : c->getElements()) {
        if (auto* sr = llvm::dyn_cast<llvm::DISubrange>(e)) {
          auto* count = sr->getCount().dyn_cast<llvm::ConstantInt*>();
          dims += "[" + (count ? std::to_string(count->getSExtValue()) : std::string()) + "]";
        }
      }
      return "navion::rtl::id<" + spell(c->getBaseType(), irWidth) + dims + ">";
    }
    return qualified(c->getScope(), c->getName().str());
  }
  return "void";
}

std::string trim(const std::string& s) {
  size_t a = s.find_first_not_of(' '), b = s.find_last_not_of(' ');
  return a == std::string::npos ? "" : s.substr(a, b - a + 1);
}

}  // namespace

std::vector<std::string> splitParameterList(const std::string& list) {
  std::vector<std::string> out;
  std::string inner = list;
  if (!inner.empty() && inner.front() == '(') inner = inner.substr(1);
  if (!inner.empty() && inner.back() == ')') inner.pop_back();
  int depth = 0;
  std::string cur;
  for (char c : inner) {
    if (c == '(' || c == '<' || c == '[') ++depth;
    if (c == ')' || c == '>' || c == ']') --depth;
    if (c == ',' && depth == 0) {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  if (!trim(cur).empty()) out.push_back(trim(cur));
  return out;
}

CppSignature cppSignature(const llvm::Function& top, const std::vector<std::string>& sources) {
  CppSignature sig;
  sig.name = sourceName(&top);
  const llvm::DISubprogram* sp = top.getSubprogram();
  if (!sp)
    throw CompileError(sig.name + ": error: the kernel was compiled without debug information");
  llvm::DITypeRefArray types = sp->getType()->getTypeArray();
  unsigned retWidth =
      top.getReturnType()->isIntegerTy() ? top.getReturnType()->getIntegerBitWidth() : 0;
  sig.returnType = types.size() ? spell(types[0], retWidth) : "void";

  std::vector<std::string> demangledParams;
  bool haveMangled = false;
  {
    llvm::ItaniumPartialDemangler d;
    std::string mangled = top.getName().str();
    if (!d.partialDemangle(mangled.c_str()) && d.isFunction()) {
      size_t n = 0;
      char* params = d.getFunctionParameters(nullptr, &n);
      if (params) {
        demangledParams = splitParameterList(params);
        haveMangled = true;
        std::free(params);
      }
    }
  }
  size_t nparams = types.size() ? types.size() - 1 : 0;
  if (top.arg_size() != nparams || top.hasStructRetAttr()) {
    throw CompileError(locationOf(&top) +
                       ": error: the top function passes or returns a struct by value in several "
                       "registers; pass it through a pointer parameter instead");
  }
  NameTable names;
  for (size_t i = 0; i < nparams; ++i) {
    CppParam p;
    const llvm::Argument* arg = top.getArg(unsigned(i));
    unsigned w = arg->getType()->isIntegerTy() ? arg->getType()->getIntegerBitWidth() : 0;
    p.type = haveMangled && i < demangledParams.size()
                 ? "navion::rtl::id<" + demangledParams[i] + ">"
                 : spell(types[i + 1], w);
    std::string src = sourceName(arg);
    p.name = names.unique(verilogIdentifier(src.empty() ? "arg" + std::to_string(i) : src, "arg"));
    sig.params.push_back(p);
  }

  std::regex inc(R"(^\s*#\s*include\s*([<"])([^>"]+)[>"])");
  for (const std::string& src : sources) {
    std::ifstream in(src);
    std::string line;
    llvm::SmallString<256> dir(src);
    llvm::sys::path::remove_filename(dir);
    llvm::sys::fs::make_absolute(dir);
    while (std::getline(in, line)) {
      std::smatch m;
      if (!std::regex_search(line, m, inc)) continue;
      std::string path = m[2];
      if (m[1] == "\"") {
        llvm::SmallString<256> cand(dir);
        llvm::sys::path::append(cand, path);
        if (llvm::sys::fs::exists(cand)) {
          sig.includes.push_back("#include \"" + std::string(cand.str()) + "\"");
          continue;
        }
        sig.includes.push_back("#include \"" + path + "\"");
      } else {
        sig.includes.push_back("#include <" + path + ">");
      }
    }
  }
  return sig;
}

}  // namespace rtlgen
