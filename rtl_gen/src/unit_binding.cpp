#include "unit_binding.h"

#include <algorithm>
#include <set>
#include <tuple>

#include <llvm/IR/Instructions.h>

namespace rtlgen {
namespace {

unsigned operandWidth(const CdfgOp& op) {
  const llvm::Value* v = op.inst->getOperand(0);
  return v->getType()->isIntegerTy() ? v->getType()->getIntegerBitWidth() : 0;
}

bool isIterative(OpKind k) {
  return k == OpKind::FDiv || k == OpKind::FSqrt || k == OpKind::UDiv || k == OpKind::SDiv ||
         k == OpKind::URem || k == OpKind::SRem;
}

// A quotient and a remainder of the same operands, started together, come from one divider.
bool sameOperands(const llvm::Instruction* a, const llvm::Instruction* b) {
  return a->getNumOperands() == b->getNumOperands() && a->getOperand(0) == b->getOperand(0) &&
         a->getOperand(1) == b->getOperand(1);
}

}  // namespace

std::string unitKind(const CdfgOp& op, const OpSchedule& os, const DelayModel& model) {
  auto signedness = [&] { return std::string(op.isSigned ? "s" : "u"); };
  switch (op.kind) {
    case OpKind::FAdd:
    case OpKind::FSub:
      return "fp64_add";
    case OpKind::FMul:
      return "fp64_mul";
    case OpKind::FDiv:
      return "fp64_div";
    case OpKind::FSqrt:
      return "fp64_sqrt";
    case OpKind::FCmp:
      return "fp64_cmp";
    case OpKind::FFromInt:
      return "fp64_from_int_" + std::to_string(operandWidth(op)) + signedness();
    case OpKind::FToInt:
      return "fp64_to_int_" + std::to_string(op.width) + signedness();
    case OpKind::FFromF32:
      return "fp64_from_f32";
    case OpKind::FToF32:
      return "fp64_to_f32";
    case OpKind::Mul:
      if (op.width < model.mulPipelineWidth) return "";
      return "navion_mul_" + std::to_string(op.width) + "_" +
             std::to_string(os.endState - os.state);
    case OpKind::UDiv:
    case OpKind::SDiv:
    case OpKind::URem:
    case OpKind::SRem:
      if (op.width <= 1) return "";
      return "navion_div_" + std::to_string(op.width) + signedness();
    default:
      return "";
  }
}

UnitBinding bindUnits(const Cdfg& cdfg, const Schedule& schedule, const DelayModel& model,
                      bool share) {
  // Pipelined loops: block -> (loop index, II).
  std::vector<int> loopOf(cdfg.blocks.size(), -1);
  for (size_t k = 0; k < schedule.loops.size(); ++k)
    if (schedule.loops[k].iiAchieved > 0)
      for (int b : schedule.loops[k].blocks) loopOf[size_t(b)] = int(k);

  struct Candidate {
    int block, op;
    std::string kind;
    // When the unit is in use: pipelined units one slot (owner, slot); iterative
    // units an interval [from, to) of one block visit (owner = block).
    int owner, from, to;
    bool exclusive;  // an iterative operation of a pipelined loop: its own unit
  };
  std::vector<Candidate> cands;
  for (size_t b = 0; b < cdfg.blocks.size(); ++b) {
    const CdfgBlock& block = cdfg.blocks[b];
    for (size_t i = 0; i < block.ops.size(); ++i) {
      const OpSchedule& os = schedule.blocks[b].ops[i];
      std::string kind = unitKind(block.ops[i], os, model);
      if (kind.empty()) continue;
      Candidate c{int(b), int(i), kind, int(b), os.state, os.endState, false};
      const int loop = loopOf[b];
      if (isIterative(block.ops[i].kind)) {
        c.exclusive = loop >= 0;
      } else if (loop >= 0) {
        // Every block of the loop runs in the header's II states.
        const LoopPipeline& L = schedule.loops[size_t(loop)];
        c.owner = -1 - L.header;
        c.from = os.state % L.iiAchieved;
      }
      cands.push_back(std::move(c));
    }
  }
  std::stable_sort(cands.begin(), cands.end(), [](const Candidate& x, const Candidate& y) {
    return std::tie(x.kind, x.owner, x.from) < std::tie(y.kind, y.owner, y.from);
  });

  UnitBinding out;
  struct Busy {
    std::set<std::pair<int, int>> slots;  // pipelined: (owner, slot)
    std::vector<std::tuple<int, int, int, const llvm::Instruction*>>
        intervals;  // iterative: (block, from, to, op)
    bool exclusive = false;
  };
  std::vector<Busy> busy;
  for (const Candidate& c : cands) {
    const bool iter = isIterative(cdfg.blocks[size_t(c.block)].ops[size_t(c.op)].kind);
    auto fits = [&](size_t u) {
      const BoundUnit& unit = out.units[u];
      if (!share || unit.kind != c.kind || busy[u].exclusive || c.exclusive) return false;
      if (!iter) return !busy[u].slots.count({c.owner, c.from});
      const llvm::Instruction* mine = cdfg.blocks[size_t(c.block)].ops[size_t(c.op)].inst;
      for (auto& [blk, from, to, other] : busy[u].intervals)
        if (blk == c.block && c.from < to && from < c.to &&
            !(from == c.from && sameOperands(mine, other)))
          return false;
      return true;
    };
    size_t u = 0;
    while (u < out.units.size() && !fits(u)) ++u;
    if (u == out.units.size()) {
      out.units.push_back({c.kind, iter, {}});
      busy.emplace_back();
      busy.back().exclusive = c.exclusive;
    }
    out.units[u].ops.push_back({c.block, c.op});
    if (iter)
      busy[u].intervals.emplace_back(c.block, c.from, c.to,
                                     cdfg.blocks[size_t(c.block)].ops[size_t(c.op)].inst);
    else
      busy[u].slots.insert({c.owner, c.from});
    out.unitOf[{c.block, c.op}] = int(u);
  }
  return out;
}

}  // namespace rtlgen
