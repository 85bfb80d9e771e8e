// Diagnostics: every construct rtl_gen cannot compile is reported as
// "file:line: error: <sentence>" taken from the kernel's debug locations.
#pragma once

#include <stdexcept>
#include <string>

namespace llvm {
class DebugLoc;
class Instruction;
class Function;
class Value;
}  // namespace llvm

namespace rtlgen {

// Thrown by rtl_gen's own stages (never from inside an LLVM pass callback).
class CompileError : public std::runtime_error {
 public:
  explicit CompileError(const std::string& formatted) : std::runtime_error(formatted) {}
};

// "file:line" of an instruction, of a function's definition, or "<unknown>".
std::string locationOf(const llvm::Instruction* inst);
std::string locationOf(const llvm::Function* fn);
std::string locationOf(const llvm::DebugLoc& loc);
// Where the code an instruction was inlined from was called in the function
// it sits in (a stream access in navion/stream.h: the kernel's line).
std::string callerLocationOf(const llvm::Instruction* inst);

// The source-level name of a function (demangled, without parameters).
std::string sourceName(const llvm::Function* fn);

// The source-level name of a value (variable name from debug info when known).
std::string sourceName(const llvm::Value* value);

// The loop label written on the source lines right above a loop starting at
// `loc` (`scan_cols:`, possibly with NAVION_ directives or pragmas between),
// or "" when there is none or the source cannot be read.
std::string labelAbove(const llvm::DebugLoc& loc);

// The label written before a loop statement at `line` of `path`: "rows: for"
// on the line, or "rows:" alone on one of the five lines above (pragma
// macros with or without a trailing comment, comments and blank lines in
// between are skipped); "" when there is none.
std::string sourceLabel(const std::string& path, unsigned line);

[[noreturn]] void fail(const std::string& location, const std::string& sentence);
[[noreturn]] void fail(const llvm::Instruction* inst, const std::string& sentence);

std::string formatError(const std::string& location, const std::string& sentence);

}  // namespace rtlgen
