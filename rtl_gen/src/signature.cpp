#include "signature.h"

#include <algorithm>
#include <fstream>
#include <regex>
#include <set>

#include <llvm/BinaryFormat/Dwarf.h>
#include <llvm/Demangle/Demangle.h>
#include <llvm/IR/DebugInfoMetadata.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/Metadata.h>
#include <llvm/IR/Module.h>
#include <llvm/Support/FileSystem.h>
#include <llvm/Support/Path.h>

#include "diagnostics.h"
#include "frontend.h"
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

namespace {

// The files clang read for the kernel (frontend.h), empty for IR inputs.
std::set<std::string> readFiles(const llvm::Module& m) {
  std::set<std::string> files;
  if (const llvm::NamedMDNode* md = m.getNamedMetadata(kReadFilesMetadata))
    for (const llvm::MDNode* n : md->operands())
      if (auto* s = llvm::dyn_cast<llvm::MDString>(n->getOperand(0)))
        files.insert(s->getString().str());
  return files;
}

bool isSourceFile(llvm::StringRef path) {
  const llvm::StringRef ext = llvm::sys::path::extension(path);
  for (const char* e : {".c", ".cc", ".cp", ".cpp", ".cxx", ".c++", ".C", ".CPP"})
    if (ext == e) return true;
  return false;
}

// The named classes, structs, unions and enums a signature type mentions
// (through pointers, references, arrays, typedefs and template arguments).
void namedTypes(const llvm::DIType* t, std::set<const llvm::DIType*>& out) {
  while (t) {
    if (auto* d = llvm::dyn_cast<llvm::DIDerivedType>(t)) {
      if (d->getTag() == llvm::dwarf::DW_TAG_typedef && !d->getName().empty() && d->getFile() &&
          !d->getFile()->getFilename().empty())
        out.insert(d);
      t = d->getBaseType();
    } else if (auto* c = llvm::dyn_cast<llvm::DICompositeType>(t)) {
      if (c->getTag() == llvm::dwarf::DW_TAG_array_type) {
        t = c->getBaseType();
        continue;
      }
      if (!out.insert(c).second) return;
      for (const llvm::DITemplateParameter* p : c->getTemplateParams())
        if (auto* tp = llvm::dyn_cast_or_null<llvm::DIType>(p->getType())) namedTypes(tp, out);
      return;
    } else {
      return;
    }
  }
}

std::string absolutePath(const llvm::DIFile* f) {
  llvm::SmallString<256> p(f->getFilename());
  if (!llvm::sys::path::is_absolute(p)) {
    p = f->getDirectory();
    llvm::sys::path::append(p, f->getFilename());
  }
  llvm::sys::path::remove_dots(p, true);
  return std::string(p.str());
}

// The #include lines of <top>_rtl.h: the headers the kernel sources include
// directly and clang actually read (an #include under a false #if is not
// taken), never a .c or .cpp file (a program's own sources, with its main),
// plus the headers declaring the named types of the top's signature.
std::vector<std::string> wrapperIncludes(const llvm::Function& top,
                                         const std::vector<std::string>& sources) {
  const std::set<std::string> read = readFiles(*top.getParent());
  auto wasRead = [&](const std::string& path) { return read.empty() || read.count(path) != 0; };
  auto readEndingIn = [&](const std::string& tail) {
    if (read.empty()) return true;
    for (const std::string& f : read)
      if (f.size() > tail.size() && llvm::StringRef(f).endswith("/" + tail)) return true;
    return false;
  };
  std::vector<std::string> lines;
  std::set<std::string> included;  // absolute paths of quoted includes
  auto add = [&](const std::string& line) {
    if (std::find(lines.begin(), lines.end(), line) == lines.end()) lines.push_back(line);
  };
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
      const std::string path = m[2];
      if (isSourceFile(path)) continue;
      if (m[1] == "\"") {
        llvm::SmallString<256> cand(dir);
        llvm::sys::path::append(cand, path);
        llvm::sys::path::remove_dots(cand, true);
        if (llvm::sys::fs::exists(cand)) {
          if (!wasRead(std::string(cand.str()))) continue;
          included.insert(std::string(cand.str()));
          add("#include \"" + std::string(cand.str()) + "\"");
          continue;
        }
        if (readEndingIn(path)) add("#include \"" + path + "\"");
      } else if (readEndingIn(path)) {
        add("#include <" + path + ">");
      }
    }
  }
  // Headers declaring the signature's types that no direct include names.
  std::set<const llvm::DIType*> types;
  if (const llvm::DISubprogram* sp = top.getSubprogram())
    for (const llvm::DIType* t : sp->getType()->getTypeArray()) namedTypes(t, types);
  for (const llvm::DIType* t : types) {
    const llvm::DIFile* f = t->getFile();
    if (!f || f->getFilename().empty()) continue;
    const std::string path = absolutePath(f);
    // A type declared in a source file cannot be included (the caller of
    // the wrapper must declare it itself, as for the native kernel).
    if (isSourceFile(path)) continue;
    // System headers (the standard library's internals) are reached through
    // the sources' own #include <...> lines above.
    if (llvm::StringRef(path).startswith("/usr/") || included.count(path)) continue;
    add("#include \"" + path + "\"");
  }
  return lines;
}

}  // namespace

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

  sig.includes = wrapperIncludes(top, sources);
  if (const llvm::DISubprogram* s = top.getSubprogram())
    sig.cLinkage = s->getUnit() && (s->getUnit()->getSourceLanguage() == llvm::dwarf::DW_LANG_C11 ||
                                    s->getUnit()->getSourceLanguage() == llvm::dwarf::DW_LANG_C99 ||
                                    s->getUnit()->getSourceLanguage() == llvm::dwarf::DW_LANG_C89 ||
                                    s->getUnit()->getSourceLanguage() == llvm::dwarf::DW_LANG_C);
  return sig;
}

}  // namespace rtlgen
