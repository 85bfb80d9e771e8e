// Wrapper emitter: the C++ function rtl::<top>(...) with the kernel's own
// signature. It drives the Verilated model through the handshake, serves the
// memory ports from the caller's arrays (read latency 1) and records the
// cycle count from start to done. Compiled with NAVION_RTL_PROFILE=1 (the
// model Verilated with -DNAVION_PROFILE), it also counts the cycles spent in
// each FSM state and hands them to navion::rtl::record_profile.
#pragma once

#include <string>

#include "signature.h"
#include "verilog_emitter.h"

namespace rtlgen {

struct WrapperFiles {
  std::string header;  // <name>_rtl.h
  std::string source;  // <name>_rtl.cpp
};

WrapperFiles emitWrapper(const CppSignature& signature, const ModuleInterface& interface);

}  // namespace rtlgen
