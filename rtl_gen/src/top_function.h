// The top function named on the command line (--top): found in the linked
// module by its C++ name (or LLVM name), given external linkage so that no
// LLVM pass deletes it, or a clear error saying why it is not there.
#pragma once

#include <string>

namespace llvm {
class Module;
}  // namespace llvm

namespace rtlgen {

// The name that identifies the top function `name` (findFunction,
// hierarchy.h): `name` itself when it is a function's LLVM or source name,
// else the source name of the one template instance `name<...>` ("k<3>"). Makes it external (a
// static, anonymous-namespace or inline top would otherwise be deleted once its callers are
// inlined). Throws CompileError when there is no such definition, or several.
std::string resolveTopFunction(llvm::Module& module, const std::string& name);

}  // namespace rtlgen
