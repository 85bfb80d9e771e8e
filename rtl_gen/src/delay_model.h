// Delay model: one table of combinational delay (ns) and latency (cycles)
// per operator kind and bit width. Numbers are those of a mid-range FPGA
// or a 65 nm cell library at nominal corner: a 32-bit add ~1.8 ns, a 32x32
// multiply ~5 ns. The scheduler chains combinational operators while the sum
// of delays fits the clock period; multi-cycle operators (multiply from 16
// bits, divide, memory read) are placed across states.
#pragma once

#include <string>

#include "unit_limits.h"

namespace rtlgen {

enum class OpKind {
  Add,
  Sub,
  Mul,
  UDiv,
  SDiv,
  URem,
  SRem,
  Shl,
  LShr,
  AShr,
  And,
  Or,
  Xor,
  ICmp,
  Select,
  ZExt,
  SExt,
  Trunc,
  Freeze,
  Min,
  Max,
  Abs,
  Ctlz,
  Cttz,
  Ctpop,
  Bswap,
  Bitreverse,
  Fshl,
  Fshr,
  UAddSat,
  USubSat,
  SAddSat,
  SSubSat,
  Load,
  Store,
  // binary64 operators of rtl_gen/lib/fp64 (fp_lowering.h) and the identity bitcast
  FAdd,
  FSub,
  FMul,
  FDiv,
  FSqrt,
  FCmp,
  FFromInt,
  FToInt,
  FFromF32,
  FToF32,
  BitCast,
  // blocking stream operators (navion/stream.h): a state of their own that
  // waits for the FIFO's valid (read) or ready (write)
  StreamRead,
  StreamWrite,
  // a call of a NAVION_NO_INLINE function: start the sub-module, wait for its done
  SubCall,
  // exit / _Exit / quick_exit / abort (kernel_exit.h): sets exit_kind and exit_status
  Exit,
  Phi,
  Br,
  Switch,
  Ret,
  Unreachable,
};

const char* opKindName(OpKind kind);

// Operators that wait on a handshake: their state is held until it fires.
bool isWaitOp(OpKind kind);

struct OpTiming {
  double delayNs = 0;    // combinational delay (for multi-cycle units: input setup)
  unsigned latency = 0;  // 0: combinational, chained; n: result valid n states later
  double outputNs = 0;   // delay from the state's start until a multi-cycle result is valid
};

struct DelayModel {
  double clockNs = 10.0;           // target clock period
  unsigned mulPipelineWidth = 16;  // multiplies at least this wide use the pipelined library unit
  double memoryAddressNs = 0.5;    // setup of a memory address/enable before the clock edge
  double memoryReadNs = 1.2;       // clock-to-data of a synchronous RAM read
  UnitLimits units;  // binary64 units per class, the schedulers' resource limit (unit_limits.h)
  int iterativeCopies = 1;  // --fp64-copies: copies of a divider / square root per operation of a
                            // pipelined loop, started in turn by successive iterations

  OpTiming timing(OpKind kind, unsigned width) const;

  // The configuration of a binary64 unit for this clock: the module's
  // parameter (LATENCY of add/mul, BITS of div/sqrt; 0 if it has none), its
  // latency in cycles and the longest logic path of one of its stages (ns,
  // docs/fp64.md). Pipelined units take the smallest latency whose stage fits
  // 80 % of the clock period.
  struct Fp64Unit {
    int param = 0;
    unsigned latency = 1;
    double stageNs = 0;
  };
  Fp64Unit fp64Unit(OpKind kind) const;
};

bool isFp64Kind(OpKind kind);

}  // namespace rtlgen
