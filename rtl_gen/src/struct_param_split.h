// A pointer parameter to one struct whose fields have different element
// types (be_system: bool touched[] next to double arrays) becomes one memory
// port per field. Before memory lowering, every address into such a
// parameter is rebased on a per-field base (a GEP of the field's byte
// offset, created in the entry block); memory lowering treats each base as
// its own object, a port of the parameter at the field's offset with the
// stride of the field's elements.
#pragma once

#include <cstdint>
#include <map>
#include <string>

namespace llvm {
class Argument;
class Function;
class StructType;
class Value;
}  // namespace llvm

namespace rtlgen {

struct FieldBase {
  llvm::Argument* arg = nullptr;
  uint64_t offset = 0;      // bytes from the start of the struct
  std::string name;         // <parameter>_<member> (or _f<offset> without debug info)
  uint64_t hostStride = 0;  // bytes between words in the caller's object; 0: the element size
};

// Rebases the accesses of every eligible parameter of `top`; the map holds
// each field base created. A parameter is eligible when every use of it is a
// GEP (0, <constant field>, ...) through one struct type, a constant-offset
// GEP, or a load/store at offset 0, at least two fields are used, and the
// struct's scalars differ in size.
std::map<const llvm::Value*, FieldBase> splitStructParams(llvm::Function& top);

// The struct a pointer parameter points to, from its debug info type; null
// when it is not a named struct of the module.
llvm::StructType* parameterStruct(llvm::Argument* arg);

}  // namespace rtlgen
