#include "delay_model.h"

#include <cmath>
#include <iterator>

namespace rtlgen {

const char* opKindName(OpKind kind) {
  switch (kind) {
    case OpKind::Add:
      return "add";
    case OpKind::Sub:
      return "sub";
    case OpKind::Mul:
      return "mul";
    case OpKind::UDiv:
      return "udiv";
    case OpKind::SDiv:
      return "sdiv";
    case OpKind::URem:
      return "urem";
    case OpKind::SRem:
      return "srem";
    case OpKind::Shl:
      return "shl";
    case OpKind::LShr:
      return "lshr";
    case OpKind::AShr:
      return "ashr";
    case OpKind::And:
      return "and";
    case OpKind::Or:
      return "or";
    case OpKind::Xor:
      return "xor";
    case OpKind::ICmp:
      return "icmp";
    case OpKind::Select:
      return "select";
    case OpKind::ZExt:
      return "zext";
    case OpKind::SExt:
      return "sext";
    case OpKind::Trunc:
      return "trunc";
    case OpKind::Freeze:
      return "freeze";
    case OpKind::Min:
      return "min";
    case OpKind::Max:
      return "max";
    case OpKind::Abs:
      return "abs";
    case OpKind::Ctlz:
      return "ctlz";
    case OpKind::Cttz:
      return "cttz";
    case OpKind::Ctpop:
      return "ctpop";
    case OpKind::Bswap:
      return "bswap";
    case OpKind::Bitreverse:
      return "bitreverse";
    case OpKind::Fshl:
      return "fshl";
    case OpKind::Fshr:
      return "fshr";
    case OpKind::UAddSat:
      return "uadd.sat";
    case OpKind::USubSat:
      return "usub.sat";
    case OpKind::SAddSat:
      return "sadd.sat";
    case OpKind::SSubSat:
      return "ssub.sat";
    case OpKind::Load:
      return "load";
    case OpKind::Store:
      return "store";
    case OpKind::StreamRead:
      return "stream.read";
    case OpKind::StreamWrite:
      return "stream.write";
    case OpKind::SubCall:
      return "call";
    case OpKind::Exit:
      return "exit";
    case OpKind::Phi:
      return "phi";
    case OpKind::Br:
      return "br";
    case OpKind::Switch:
      return "switch";
    case OpKind::Ret:
      return "ret";
    case OpKind::Unreachable:
      return "unreachable";
    case OpKind::FAdd:
      return "fadd";
    case OpKind::FSub:
      return "fsub";
    case OpKind::FMul:
      return "fmul";
    case OpKind::FDiv:
      return "fdiv";
    case OpKind::FSqrt:
      return "fsqrt";
    case OpKind::FCmp:
      return "fcmp";
    case OpKind::FFromInt:
      return "itofp";
    case OpKind::FToInt:
      return "fptoi";
    case OpKind::FFromF32:
      return "fpext";
    case OpKind::FToF32:
      return "fptrunc";
    case OpKind::BitCast:
      return "bitcast";
  }
  return "?";
}

OpTiming DelayModel::timing(OpKind kind, unsigned width) const {
  const double w = width == 0 ? 1 : width;
  const double lg = std::log2(w < 2 ? 2 : w);
  const double adder = 0.5 + 0.04 * w;  // ripple/carry-select blend
  switch (kind) {
    case OpKind::Add:
    case OpKind::Sub:
      return {adder};
    case OpKind::ICmp:
    case OpKind::Min:
    case OpKind::Max:
      return {adder + (kind == OpKind::ICmp ? 0.0 : 0.4)};
    case OpKind::Abs:
    case OpKind::UAddSat:
    case OpKind::USubSat:
    case OpKind::SAddSat:
    case OpKind::SSubSat:
      return {adder + 0.4};
    case OpKind::And:
    case OpKind::Or:
    case OpKind::Xor:
      return {0.3};
    case OpKind::Select:
      return {0.4};
    case OpKind::Shl:
    case OpKind::LShr:
    case OpKind::AShr:
    case OpKind::Fshl:
    case OpKind::Fshr:
      return {0.4 + 0.3 * lg};
    case OpKind::Ctlz:
    case OpKind::Cttz:
    case OpKind::Ctpop:
      return {0.5 + 0.45 * lg};
    case OpKind::ZExt:
    case OpKind::SExt:
    case OpKind::Trunc:
    case OpKind::Freeze:
    case OpKind::Bswap:
    case OpKind::Bitreverse:
      return {0.0};
    case OpKind::Mul: {
      double d = 1.0 + 0.9 * lg + 0.03 * w;
      if (width < mulPipelineWidth) return {d};
      unsigned stages = unsigned(std::ceil(d / clockNs));
      return {memoryAddressNs, stages < 1 ? 1u : stages, 0.3};
    }
    case OpKind::UDiv:
    case OpKind::SDiv:
    case OpKind::URem:
    case OpKind::SRem:
      if (width <= 1) return {0.0};
      // navion_div: one quotient bit per cycle, plus load and sign fix-up.
      return {memoryAddressNs, width + 1, 0.3 + adder};
    case OpKind::Load:
      return {memoryAddressNs, 1, memoryReadNs};
    case OpKind::Store:
      return {memoryAddressNs};
    case OpKind::Ret:
    case OpKind::Unreachable:
    case OpKind::Exit:
      return {0.1};  // register setup of the return value (the exit status)
    case OpKind::Phi:
    case OpKind::Br:
    case OpKind::Switch:
      return {0.4};  // next-state and phi-copy multiplexers
    case OpKind::BitCast:
      return {0.0};
    case OpKind::StreamRead:
    case OpKind::StreamWrite:
    case OpKind::SubCall:
      return {0.0};  // the FIFO's data and handshake come straight from registers
    case OpKind::FAdd:
    case OpKind::FSub:
    case OpKind::FMul:
    case OpKind::FDiv:
    case OpKind::FSqrt:
    case OpKind::FCmp:
    case OpKind::FFromInt:
    case OpKind::FToInt:
    case OpKind::FFromF32:
    case OpKind::FToF32: {
      // The operands feed the first stage's logic directly (as with navion_mul).
      Fp64Unit u = fp64Unit(kind);
      return {u.stageNs, u.latency, 0.3};
    }
  }
  return {};
}

bool isWaitOp(OpKind kind) {
  return kind == OpKind::StreamRead || kind == OpKind::StreamWrite || kind == OpKind::SubCall;
}

bool isFp64Kind(OpKind kind) {
  switch (kind) {
    case OpKind::FAdd:
    case OpKind::FSub:
    case OpKind::FMul:
    case OpKind::FDiv:
    case OpKind::FSqrt:
    case OpKind::FCmp:
    case OpKind::FFromInt:
    case OpKind::FToInt:
    case OpKind::FFromF32:
    case OpKind::FToF32:
      return true;
    default:
      return false;
  }
}

DelayModel::Fp64Unit DelayModel::fp64Unit(OpKind kind) const {
  // Latency and longest stage per parameter value (Yosys 0.23 + osu018
  // estimates of rtl_gen/lib/fp64/synth_report.sh, docs/fp64.md).
  struct Option {
    int param;
    unsigned latency;
    double stageNs;
  };
  static const Option add[] = {{1, 1, 14.4}, {2, 2, 7.4}, {4, 4, 3.9}};
  static const Option mul[] = {{1, 1, 16.9}, {2, 2, 8.6}, {4, 4, 5.0}};
  static const Option div[] = {{4, 16, 7.8}, {2, 30, 5.1}};  // BITS = 4, 2
  static const Option sqrt[] = {{4, 16, 9.1}, {2, 30, 4.9}};
  auto pick = [&](const Option* o, size_t n) {
    for (size_t i = 0; i < n; ++i)
      if (o[i].stageNs <= 0.8 * clockNs) return Fp64Unit{o[i].param, o[i].latency, o[i].stageNs};
    return Fp64Unit{o[n - 1].param, o[n - 1].latency, o[n - 1].stageNs};
  };
  switch (kind) {
    case OpKind::FAdd:
    case OpKind::FSub:
      return pick(add, std::size(add));
    case OpKind::FMul:
      return pick(mul, std::size(mul));
    case OpKind::FDiv:
      return pick(div, std::size(div));
    case OpKind::FSqrt:
      return pick(sqrt, std::size(sqrt));
    case OpKind::FCmp:
      return {0, 1, 1.4};
    case OpKind::FFromInt:
      return {0, 2, 5.0};
    case OpKind::FToInt:
      return {0, 2, 1.6};
    case OpKind::FFromF32:
      return {0, 1, 2.6};
    case OpKind::FToF32:
      return {0, 2, 3.2};
    default:
      return {};
  }
}

}  // namespace rtlgen
