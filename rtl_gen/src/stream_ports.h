// Stream ports: the navion::stream parameters of a module (navion/stream.h).
//
// After memory lowering a stream is a pointer parameter used only by
//   %raw = call i64 @navion_stream_read(ptr %s, i32 <bits>)
//   call void @navion_stream_write(ptr %s, i64 %raw, i32 <bits>)
// A parameter read somewhere is an input stream (<n>_data, <n>_valid in,
// <n>_ready out), one written somewhere an output stream (<n>_data,
// <n>_valid out, <n>_ready in); a process that does both is an error, as is
// a stream declared anywhere but in a dataflow region. Where every access
// sits in straight-line code or in loops with constant trip counts, the
// number of elements one call moves is known (`count`), and a dataflow
// region checks that writer and reader agree (dataflow_region.h).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace llvm {
class Function;
class Value;
}  // namespace llvm

namespace rtlgen {

enum class StreamDir { In, Out };

struct StreamPort {
  std::string name;        // Verilog base name
  std::string sourceName;  // the C++ parameter
  int argIndex = -1;
  unsigned bits = 0;              // element width
  StreamDir dir = StreamDir::In;  // In: the module reads it
  std::optional<uint64_t> count;  // elements per call, when known statically
  std::string location;           // file:line of the first access
};

bool isStreamRead(const llvm::Value* v);
bool isStreamWrite(const llvm::Value* v);
bool isStreamDeclare(const llvm::Value* v);
bool isDataflowMarker(const llvm::Value* v);

// The stream operated on by a stream read or write (its pointer operand).
const llvm::Value* streamOf(const llvm::Value* access);

// The stream parameters of `fn` (in parameter order, names not yet unique);
// throws CompileError (file:line) for a stream read and written, one that
// is not a parameter, or a local stream outside a dataflow region.
std::vector<StreamPort> findStreamPorts(llvm::Function& fn);

}  // namespace rtlgen
