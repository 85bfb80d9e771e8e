#include "shared_unit_emitter.h"

#include <set>
#include <sstream>

#include <llvm/IR/Constants.h>
#include <llvm/IR/Instructions.h>

#include "diagnostics.h"
#include "pipeline_emitter.h"

namespace rtlgen {

bool SharedUnitEmitter::sharedUnit(int b, int i) const {
  const BoundUnit* u = c_.binding.unitFor(b, i);
  return u && u->ops.size() > 1;
}

// The state (index into c_.fsm.stateNames) in which operation i of block b starts.
int SharedUnitEmitter::issueState(int b, int i) const {
  int st = c_.s.blocks[size_t(b)].ops[size_t(i)].state;
  if (c_.fsm.blockLoop[size_t(b)] >= 0)
    st %= c_.fsm.pipes[size_t(c_.fsm.blockLoop[size_t(b)])]->iiAchieved;
  return c_.fsm.firstState[size_t(b)] + st;
}

std::string SharedUnitEmitter::sharedUnitName(const std::string& kind) {
  static const char* const sfx[] = {"",   "_a", "_b",     "_x",  "_sub", "_pred", "_start",
                                    "_r", "_q", "_valid", "_eq", "_lt",  "_gt",   "_un"};
  for (int n = 0;; ++n) {
    std::string base = "fu_" + kind + "_" + std::to_string(n);
    bool taken = c_.names.has("u_" + base);
    for (const char* s : sfx) taken = taken || c_.names.has(base + s);
    if (taken) continue;
    c_.names.reserve("u_" + base);
    for (const char* s : sfx) c_.names.reserve(base + s);
    return base;
  }
}

// The result wire of operation i of block b, bound to a shared unit.
void SharedUnitEmitter::emitSharedUse(int b, int i, std::ostream& wires, std::ostream& units) {
  const int u = c_.binding.unitOf.at({b, i});
  if (!sharedNames_.count(u)) emitSharedUnit(u, wires, units);
  const std::string& base = sharedNames_.at(u);
  const CdfgOp& op = c_.g.blocks[size_t(b)].ops[size_t(i)];
  std::string out = base + "_r";
  if (op.kind == OpKind::UDiv || op.kind == OpKind::SDiv) out = base + "_q";
  wires << "  wire " << verilogRange(op.width) << c_.valueName.at(op.inst) << " = " << out << ";";
  if (op.inst->getDebugLoc()) {
    std::string loc = locationOf(op.inst);
    wires << "  // " << loc.substr(loc.find_last_of('/') + 1);
  }
  wires << "\n";
}

void SharedUnitEmitter::emitSharedUnit(int u, std::ostream& wires, std::ostream& units) {
  const BoundUnit& bu = c_.binding.units[size_t(u)];
  const auto [b0, i0] = bu.ops.front();
  const CdfgOp& first = c_.g.blocks[size_t(b0)].ops[size_t(i0)];
  const OpKind kind = first.kind;
  const std::string base = sharedUnitName(bu.kind);
  sharedNames_[u] = base;

  // Ports driven per operation: name, width, and each operation's expression.
  struct Drive {
    std::string port;
    unsigned width;
    std::vector<std::string> perOp;
  };
  std::vector<Drive> drives;
  auto addDrive = [&](const std::string& port, unsigned w, auto&& expr) {
    Drive d{port, w, {}};
    for (auto [b, i] : bu.ops) d.perOp.push_back(expr(b, i));
    drives.push_back(std::move(d));
  };
  auto operand = [&](unsigned k) {
    return [this, k](int b, int i) {
      const CdfgOp& op = c_.g.blocks[size_t(b)].ops[size_t(i)];
      return c_.ref(op.inst->getOperand(k), b, c_.s.blocks[size_t(b)].ops[size_t(i)].state);
    };
  };
  const unsigned w0 = valueWidth(first.inst->getOperand(0));
  std::string mod, params, outs;
  uint64_t regBits = 0;
  if (isFp64Kind(kind)) {
    DelayModel::Fp64Unit cfg = c_.model.fp64Unit(kind);
    mod = fp64Module(kind);
    c_.libs.insert("fp64/" + mod);
    for (const std::string& n : fp64Needs(kind)) c_.libs.insert("fp64/" + n);
    regBits = uint64_t(cfg.latency) * first.width;
    ++c_.fp64Units;
    switch (kind) {
      case OpKind::FAdd:
      case OpKind::FSub:
        params = " #(.LATENCY(" + std::to_string(cfg.param) + "))";
        addDrive("a", 64, operand(0));
        addDrive("b", 64, operand(1));
        addDrive("sub", 1, [this](int b, int i) {
          return std::string(c_.g.blocks[size_t(b)].ops[size_t(i)].kind == OpKind::FSub ? "1'b1"
                                                                                        : "1'b0");
        });
        break;
      case OpKind::FMul:
        params = " #(.LATENCY(" + std::to_string(cfg.param) + "))";
        addDrive("a", 64, operand(0));
        addDrive("b", 64, operand(1));
        break;
      case OpKind::FDiv:
      case OpKind::FSqrt:
        params = " #(.BITS(" + std::to_string(cfg.param) + "))";
        addDrive("a", 64, operand(0));
        if (kind == OpKind::FDiv) addDrive("b", 64, operand(1));
        outs = ", .valid(" + base + "_valid)";
        wires << "  wire " << base << "_valid;\n";
        break;
      case OpKind::FCmp:
        addDrive("a", 64, operand(0));
        addDrive("b", 64, operand(1));
        addDrive("pred", 4, [this](int b, int i) {
          const llvm::Instruction* inst = c_.g.blocks[size_t(b)].ops[size_t(i)].inst;
          return "4'd" +
                 std::to_string(llvm::cast<llvm::ConstantInt>(inst->getOperand(2))->getZExtValue());
        });
        outs = ", .eq(" + base + "_eq), .lt(" + base + "_lt), .gt(" + base + "_gt), .un(" + base +
               "_un)";
        wires << "  wire " << base << "_eq, " << base << "_lt, " << base << "_gt, " << base
              << "_un;\n";
        break;
      case OpKind::FFromInt:
        params =
            " #(.W(" + std::to_string(w0) + "), .SIGNED(" + (first.isSigned ? "1" : "0") + "))";
        addDrive("x", w0, operand(0));
        break;
      case OpKind::FToInt:
        params = " #(.W(" + std::to_string(first.width) + "), .SIGNED(" +
                 (first.isSigned ? "1" : "0") + "))";
        addDrive("a", 64, operand(0));
        break;
      default:
        addDrive("a", w0, operand(0));
        break;
    }
    wires << "  wire " << verilogRange(first.width) << base << "_r;\n";
    outs = ", .r(" + base + "_r)" + outs;
  } else if (kind == OpKind::Mul) {
    const OpSchedule& os = c_.s.blocks[size_t(b0)].ops[size_t(i0)];
    unsigned stages = unsigned(os.endState - os.state);
    mod = "navion_mul";
    params = " #(.W(" + std::to_string(first.width) + "), .STAGES(" + std::to_string(stages) + "))";
    c_.libs.insert("navion_mul");
    addDrive("a", first.width, operand(0));
    addDrive("b", first.width, operand(1));
    wires << "  wire " << verilogRange(first.width) << base << "_r;\n";
    outs = ", .p(" + base + "_r)";
    regBits = uint64_t(stages) * first.width;
    ++c_.multipliers;
  } else {
    mod = "navion_div";
    params = " #(.W(" + std::to_string(first.width) + "), .SIGNED(" + (first.isSigned ? "1" : "0") +
             "))";
    c_.libs.insert("navion_div");
    addDrive("a", first.width, operand(0));
    addDrive("b", first.width, operand(1));
    wires << "  wire " << verilogRange(first.width) << base << "_q;\n  wire "
          << verilogRange(first.width) << base << "_r;\n";
    outs = ", .q(" + base + "_q), .r(" + base + "_r)";
    regBits = 3ull * first.width + 8;
    ++c_.dividers;
  }
  c_.registerBits += regBits;

  // Operand multiplexers: the last operation's operands by default.
  std::ostringstream mux;
  mux << "  // " << mod << " shared by " << bu.ops.size() << " operations:";
  for (auto [b, i] : bu.ops)
    mux << " " << c_.valueName.at(c_.g.blocks[size_t(b)].ops[size_t(i)].inst);
  mux << "\n  always @(*) begin\n";
  for (const Drive& d : drives) {
    wires << "  reg " << verilogRange(d.width) << base << "_" << d.port << ";\n";
    mux << "    " << base << "_" << d.port << " = " << d.perOp.back() << ";\n";
  }
  // Operations started in the same state (a quotient and a remainder) have the same operands.
  std::set<int> seen = {issueState(bu.ops.back().first, bu.ops.back().second)};
  std::ostringstream cases;
  for (size_t k = 0; k + 1 < bu.ops.size(); ++k) {
    if (!seen.insert(issueState(bu.ops[k].first, bu.ops[k].second)).second) continue;
    cases << "      " << c_.fsm.stateNames[size_t(issueState(bu.ops[k].first, bu.ops[k].second))]
          << ": begin";
    for (const Drive& d : drives)
      cases << " " << base << "_" << d.port << " = " << d.perOp[k] << ";";
    cases << " end\n";
  }
  if (!cases.str().empty())
    mux << "    case (state)\n" << cases.str() << "      default: ;\n    endcase\n";
  mux << "  end\n";
  std::string ports = ".clk(clk)";
  if (bu.iterative) {
    std::string start;
    std::set<int> starts;
    for (auto [b, i] : bu.ops) starts.insert(issueState(b, i));
    for (int st : starts)
      start += (start.empty() ? "" : " | ") + ("(state == " + c_.fsm.stateNames[size_t(st)] + ")");
    wires << "  wire " << base << "_start = " << start << ";\n";
    ports += ", .start(" + base + "_start)";
  }
  for (const Drive& d : drives) ports += ", ." + d.port + "(" + base + "_" + d.port + ")";
  units << mux.str() << "  " << mod << params << " u_" << base << " (" << ports << outs << ");\n";
}

// A binary64 operator with a unit of its own.
void SharedUnitEmitter::emitFp64Unit(const CdfgOp& op, int b, int st, const OpSchedule& os2,
                                     std::ostream& wires, std::ostream& units) {
  llvm::Instruction* inst = op.inst;
  std::string v = c_.valueName.at(inst);
  DelayModel::Fp64Unit cfg = c_.model.fp64Unit(op.kind);
  if (unsigned(os2.endState - os2.state) != cfg.latency)
    fail(inst, "internal: binary64 unit scheduled with the wrong latency");
  std::string mod = fp64Module(op.kind);
  c_.libs.insert("fp64/" + mod);
  for (const std::string& n : fp64Needs(op.kind)) c_.libs.insert("fp64/" + n);
  auto arg = [&](unsigned i) { return c_.ref(inst->getOperand(i), b, st); };
  wires << "  wire " << verilogRange(op.width) << v << ";\n";
  std::string params, ports = ".clk(clk)";
  switch (op.kind) {
    case OpKind::FAdd:
    case OpKind::FSub:
      params = " #(.LATENCY(" + std::to_string(cfg.param) + "))";
      ports += ", .a(" + arg(0) + "), .b(" + arg(1) + "), .sub(" +
               (op.kind == OpKind::FSub ? "1'b1" : "1'b0") + ")";
      break;
    case OpKind::FMul:
      params = " #(.LATENCY(" + std::to_string(cfg.param) + "))";
      ports += ", .a(" + arg(0) + "), .b(" + arg(1) + ")";
      break;
    case OpKind::FDiv:
    case OpKind::FSqrt:
      params = " #(.BITS(" + std::to_string(cfg.param) + "))";
      // In a pipelined loop the iteration at offset st starts it (its own
      // unit, II >= its latency: modulo_scheduler.cpp).
      ports +=
          ", .start(" +
          (c_.fsm.blockLoop[size_t(b)] >= 0 ? c_.pipelines->enable(c_.fsm.blockLoop[size_t(b)], st)
                                            : c_.inState(b, st)) +
          "), .a(" + arg(0) + ")";
      if (op.kind == OpKind::FDiv) ports += ", .b(" + arg(1) + ")";
      wires << "  wire " << v << "_valid;\n";
      break;
    case OpKind::FCmp: {
      unsigned pred = unsigned(llvm::cast<llvm::ConstantInt>(inst->getOperand(2))->getZExtValue());
      ports += ", .a(" + arg(0) + "), .b(" + arg(1) + "), .pred(4'd" + std::to_string(pred) + ")";
      wires << "  wire " << v << "_eq, " << v << "_lt, " << v << "_gt, " << v << "_un;\n";
      break;
    }
    case OpKind::FFromInt:
      params = " #(.W(" + std::to_string(valueWidth(inst->getOperand(0))) + "), .SIGNED(" +
               (op.isSigned ? "1" : "0") + "))";
      ports += ", .x(" + arg(0) + ")";
      break;
    case OpKind::FToInt:
      params =
          " #(.W(" + std::to_string(op.width) + "), .SIGNED(" + (op.isSigned ? "1" : "0") + "))";
      ports += ", .a(" + arg(0) + ")";
      break;
    default:
      ports += ", .a(" + arg(0) + ")";
      break;
  }
  // A divider / square root of a loop pipelined below its latency (--fp64-
  // copies): C copies, started in turn; the result of the iteration that
  // started `latency` cycles ago comes from the copy it started.
  const bool iterative = op.kind == OpKind::FDiv || op.kind == OpKind::FSqrt;
  const int loop = c_.fsm.blockLoop[size_t(b)];
  const int ii = loop >= 0 ? c_.fsm.pipes[size_t(loop)]->iiAchieved : 0;
  const int copies = iterative && ii > 0 ? int((cfg.latency + unsigned(ii) - 1) / unsigned(ii)) : 1;
  if (copies > 1) {
    const std::string start = c_.pipelines->enable(loop, st);
    unsigned sb = 1;
    while ((1 << sb) < copies) ++sb;
    const std::string sel = v + "_sel", ds = v + "_csel";
    wires << "  reg " << verilogRange(sb) << sel << ";\n";
    c_.registerBits += sb + uint64_t(cfg.latency) * sb;
    units << "  always @(posedge clk) if (rst) " << sel << " <= " << sb << "'d0; else if (" << start
          << ") " << sel << " <= (" << sel << " == " << sb << "'d" << copies - 1 << ") ? " << sb
          << "'d0 : " << sel << " + " << sb << "'d1;\n";
    // The copy of each cycle's start, `latency` cycles later.
    units << "  always @(posedge clk) begin";
    for (unsigned d = 1; d <= cfg.latency; ++d) {
      wires << "  reg " << verilogRange(sb) << ds << d << ";\n";
      units << " " << ds << d << " <= " << (d == 1 ? sel : ds + std::to_string(d - 1)) << ";";
    }
    units << " end\n";
    std::string mux = v + "_c" + std::to_string(copies - 1),
                vmux = v + "_c" + std::to_string(copies - 1) + "_valid";
    for (int k = 0; k < copies; ++k) {
      const std::string c = v + "_c" + std::to_string(k);
      wires << "  wire " << verilogRange(op.width) << c << ";\n  wire " << c << "_valid;\n";
      std::string pk = ports;
      const std::string from = ".start(" + start + ")";
      pk.replace(pk.find(from), from.size(),
                 ".start(" + start + " && " + sel + " == " + std::to_string(sb) + "'d" +
                     std::to_string(k) + ")");
      pk += ", .r(" + c + "), .valid(" + c + "_valid)";
      units << "  " << mod << params << " u_" << c << " (" << pk << ");\n";
      if (k + 1 < copies) {
        const std::string at = ds + std::to_string(cfg.latency) + " == " + std::to_string(sb) +
                               "'d" + std::to_string(k);
        mux = "(" + at + ") ? " + c + " : " + mux;
        vmux = "(" + at + ") ? " + c + "_valid : " + vmux;
      }
    }
    units << "  assign " << v << " = " << mux << ";\n  assign " << v << "_valid = " << vmux << ";";
    if (inst->getDebugLoc()) {
      std::string loc = locationOf(inst);
      units << "  // " << loc.substr(loc.find_last_of('/') + 1) << ", " << copies << " copies";
    }
    units << "\n";
    c_.registerBits += uint64_t(copies) * cfg.latency * op.width;
    c_.fp64Units += copies;
    ++c_.fp64Operations;
    return;
  }
  ports += ", .r(" + v + ")";
  if (iterative) ports += ", .valid(" + v + "_valid)";
  if (op.kind == OpKind::FCmp)
    ports += ", .eq(" + v + "_eq), .lt(" + v + "_lt), .gt(" + v + "_gt), .un(" + v + "_un)";
  units << "  " << mod << params << " u_" << v << " (" << ports << ");";
  if (inst->getDebugLoc()) {
    std::string loc = locationOf(inst);
    units << "  // " << loc.substr(loc.find_last_of('/') + 1);
  }
  units << "\n";
  c_.registerBits += uint64_t(cfg.latency) * op.width;
  ++c_.fp64Units;
  ++c_.fp64Operations;
}

}  // namespace rtlgen
