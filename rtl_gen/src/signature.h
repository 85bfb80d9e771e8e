// The C++ signature of the top function, spelled so that a generated
// declaration in namespace rtl accepts exactly the arguments the kernel does.
// Parameter types come from the Itanium mangled name (fully qualified), the
// return type and parameter names from debug info.
#pragma once

#include <string>
#include <vector>

namespace llvm {
class Function;
}

namespace rtlgen {

struct CppParam {
  std::string type;  // usable as navion::rtl::id<type>
  std::string name;
};

struct CppSignature {
  std::string name;        // unqualified function name
  std::string returnType;  // "void" when none
  std::vector<CppParam> params;
  // #include lines for <top>_rtl.h: the headers the sources include and
  // clang read (never a .c/.cpp file), and those declaring the signature's
  // types; paths made absolute.
  std::vector<std::string> includes;
  bool cLinkage = false;  // a C function (a .c source): declared extern "C" for C++ callers
};

CppSignature cppSignature(const llvm::Function& top, const std::vector<std::string>& sources);

// Splits "(a, b<c, d>, e (*) [3])" into its top-level parts.
std::vector<std::string> splitParameterList(const std::string& list);

}  // namespace rtlgen
