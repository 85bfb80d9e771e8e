#include "expr_printer.h"

#include <cctype>
#include <ostream>

#include <llvm/ADT/APInt.h>
#include <llvm/ADT/SmallString.h>
#include <llvm/IR/Constants.h>
#include <llvm/IR/Instructions.h>

#include "diagnostics.h"

namespace rtlgen {

std::string verilogLiteral(const llvm::APInt& value) {
  unsigned w = value.getBitWidth();
  if (w == 1) return value.isZero() ? "1'b0" : "1'b1";
  llvm::SmallString<40> s;
  value.toString(s, 16, /*Signed=*/false);
  std::string hex(s.str());
  for (char& c : hex) c = char(std::tolower(static_cast<unsigned char>(c)));
  return std::to_string(w) + "'h" + hex;
}

std::string verilogRange(unsigned w) {
  return w <= 1 ? std::string() : "[" + std::to_string(w - 1) + ":0] ";
}

unsigned valueWidth(const llvm::Value* v) {
  if (v->getType()->isFloatingPointTy())
    return unsigned(v->getType()->getPrimitiveSizeInBits());  // its bits
  return v->getType()->isIntegerTy() ? v->getType()->getIntegerBitWidth() : 0;
}

std::string ExprPrinter::bits(const llvm::Value* v, unsigned hi, unsigned lo,
                              const OperandRef& ref) const {
  if (auto* ci = llvm::dyn_cast<llvm::ConstantInt>(v))
    return verilogLiteral(ci->getValue().extractBits(hi - lo + 1, lo));
  if (auto* cf = llvm::dyn_cast<llvm::ConstantFP>(v))
    return verilogLiteral(cf->getValueAPF().bitcastToAPInt().extractBits(hi - lo + 1, lo));
  if (llvm::isa<llvm::UndefValue>(v)) return verilogLiteral(llvm::APInt(hi - lo + 1, 0));
  std::string r = ref(v);
  if (valueWidth(v) == 1) return r;
  if (hi == lo) return r + "[" + std::to_string(hi) + "]";
  return r + "[" + std::to_string(hi) + ":" + std::to_string(lo) + "]";
}

std::string ExprPrinter::helper(const std::string& kind, unsigned w) {
  std::string name = "f_" + kind + "_" + std::to_string(w);
  helpers_.insert({kind, w});
  return name;
}

std::string ExprPrinter::expression(const CdfgOp& op, const OperandRef& ref) {
  llvm::Instruction* inst = op.inst;
  auto a = [&](unsigned i) { return ref(inst->getOperand(i)); };
  auto sa = [&](unsigned i) { return "$signed(" + a(i) + ")"; };
  unsigned w = op.width;
  switch (op.kind) {
    case OpKind::Add:
      return a(0) + " + " + a(1);
    case OpKind::Sub:
      return a(0) + " - " + a(1);
    case OpKind::Mul:
      return a(0) + " * " + a(1);
    case OpKind::And:
      return a(0) + " & " + a(1);
    case OpKind::Or:
      return a(0) + " | " + a(1);
    case OpKind::Xor:
      return a(0) + " ^ " + a(1);
    case OpKind::Shl:
      return a(0) + " << " + a(1);
    case OpKind::LShr:
      return a(0) + " >> " + a(1);
    case OpKind::AShr:
      return sa(0) + " >>> " + a(1);
    case OpKind::ICmp: {
      auto* c = llvm::cast<llvm::ICmpInst>(inst);
      bool s = c->isSigned();
      std::string x = s ? sa(0) : a(0), y = s ? sa(1) : a(1);
      const char* rel = "==";
      switch (c->getPredicate()) {
        case llvm::CmpInst::ICMP_EQ:
          rel = "==";
          break;
        case llvm::CmpInst::ICMP_NE:
          rel = "!=";
          break;
        case llvm::CmpInst::ICMP_UGT:
        case llvm::CmpInst::ICMP_SGT:
          rel = ">";
          break;
        case llvm::CmpInst::ICMP_UGE:
        case llvm::CmpInst::ICMP_SGE:
          rel = ">=";
          break;
        case llvm::CmpInst::ICMP_ULT:
        case llvm::CmpInst::ICMP_SLT:
          rel = "<";
          break;
        case llvm::CmpInst::ICMP_ULE:
        case llvm::CmpInst::ICMP_SLE:
          rel = "<=";
          break;
        default:
          break;
      }
      return x + " " + rel + " " + y;
    }
    case OpKind::Select:
      return a(0) + " ? " + a(1) + " : " + a(2);
    case OpKind::ZExt: {
      unsigned from = valueWidth(inst->getOperand(0));
      return "{" + std::to_string(w - from) + "'d0, " + a(0) + "}";
    }
    case OpKind::SExt: {
      unsigned from = valueWidth(inst->getOperand(0));
      std::string sign = bits(inst->getOperand(0), from - 1, from - 1, ref);
      if (from == 1) return "{" + std::to_string(w) + "{" + sign + "}}";
      return "{{" + std::to_string(w - from) + "{" + sign + "}}, " + a(0) + "}";
    }
    case OpKind::Trunc:
      return bits(inst->getOperand(0), w - 1, 0, ref);
    case OpKind::Freeze:
      return a(0);
    case OpKind::BitCast:
      return a(0);
    case OpKind::UDiv:
    case OpKind::SDiv:
      return a(0);  // 1-bit: the divisor can only be 1
    case OpKind::URem:
    case OpKind::SRem:
      return "1'b0";
    case OpKind::Min:
    case OpKind::Max: {
      std::string x = op.isSigned ? sa(0) : a(0), y = op.isSigned ? sa(1) : a(1);
      return "(" + x + (op.kind == OpKind::Min ? " < " : " > ") + y + ") ? " + a(0) + " : " + a(1);
    }
    case OpKind::Abs:
      if (w == 1) return a(0);
      return bits(inst->getOperand(0), w - 1, w - 1, ref) + " ? (" +
             verilogLiteral(llvm::APInt(w, 0)) + " - " + a(0) + ") : " + a(0);
    case OpKind::Ctlz:
      return helper("ctlz", w) + "(" + a(0) + ")";
    case OpKind::Cttz:
      return helper("cttz", w) + "(" + a(0) + ")";
    case OpKind::Ctpop:
      return helper("ctpop", w) + "(" + a(0) + ")";
    case OpKind::Bitreverse:
      return helper("bitreverse", w) + "(" + a(0) + ")";
    case OpKind::Bswap: {
      std::string s = "{";
      for (unsigned byte = 0; byte < w / 8; ++byte) {
        s += (byte ? ", " : "") + bits(inst->getOperand(0), byte * 8 + 7, byte * 8, ref);
      }
      return s + "}";
    }
    case OpKind::Fshl:
      return helper("fshl", w) + "(" + a(0) + ", " + a(1) + ", " + a(2) + ")";
    case OpKind::Fshr:
      return helper("fshr", w) + "(" + a(0) + ", " + a(1) + ", " + a(2) + ")";
    case OpKind::UAddSat:
      return helper("uaddsat", w) + "(" + a(0) + ", " + a(1) + ")";
    case OpKind::USubSat:
      return helper("usubsat", w) + "(" + a(0) + ", " + a(1) + ")";
    case OpKind::SAddSat:
      return helper("saddsat", w) + "(" + a(0) + ", " + a(1) + ")";
    case OpKind::SSubSat:
      return helper("ssubsat", w) + "(" + a(0) + ", " + a(1) + ")";
    default:
      break;
  }
  fail(inst, std::string("no Verilog form for '") + opKindName(op.kind) + "'");
}

void ExprPrinter::emitHelpers(std::ostream& os) const {
  for (auto& [kind, w] : helpers_) {
    std::string n = "f_" + kind + "_" + std::to_string(w), r = verilogRange(w),
                ws = std::to_string(w);
    std::string one = verilogLiteral(llvm::APInt(w, 1)), zero = verilogLiteral(llvm::APInt(w, 0));
    if (kind == "ctlz" || kind == "cttz" || kind == "ctpop") {
      os << "  function automatic " << r << n << "(input " << r << "x);\n"
         << "    integer i;\n    reg stop;\n    begin\n      " << n << " = " << zero
         << ";\n      stop = 1'b0;\n";
      if (kind == "ctlz") {
        os << "      for (i = " << w - 1 << "; i >= 0; i = i - 1) begin\n"
           << "        if (x[i]) stop = 1'b1;\n        if (!stop) " << n << " = " << n << " + "
           << one << ";\n"
           << "      end\n";
      } else if (kind == "cttz") {
        os << "      for (i = 0; i < " << w << "; i = i + 1) begin\n"
           << "        if (x[i]) stop = 1'b1;\n        if (!stop) " << n << " = " << n << " + "
           << one << ";\n"
           << "      end\n";
      } else {
        os << "      for (i = 0; i < " << w << "; i = i + 1) if (x[i] && !stop) " << n << " = " << n
           << " + " << one << ";\n";
      }
      os << "    end\n  endfunction\n";
    } else if (kind == "bitreverse") {
      os << "  function automatic " << r << n << "(input " << r
         << "x);\n    integer i;\n    begin\n"
         << "      " << n << " = " << zero << ";\n      for (i = 0; i < " << w << "; i = i + 1) "
         << n << "[i] = x[" << w - 1 << " - i];\n    end\n  endfunction\n";
    } else if (kind == "fshl" || kind == "fshr") {
      std::string r2 = verilogRange(2 * w);
      os << "  function automatic " << r << n << "(input " << r << "a, input " << r << "b, input "
         << r << "s);\n"
         << "    reg " << r2 << "t;\n    begin\n";
      if (kind == "fshl") {
        os << "      t = {a, b} << (s % " << ws << "'d" << w << ");\n      " << n << " = t["
           << 2 * w - 1 << ":" << w << "];\n";
      } else {
        os << "      t = {a, b} >> (s % " << ws << "'d" << w << ");\n      " << n << " = t["
           << w - 1 << ":0];\n";
      }
      os << "    end\n  endfunction\n";
    } else {
      // saturating add/sub, one bit wider internally
      std::string r1 = verilogRange(w + 1);
      os << "  function automatic " << r << n << "(input " << r << "a, input " << r
         << "b);\n    reg " << r1 << "t;\n    begin\n";
      if (kind == "uaddsat") {
        os << "      t = {1'b0, a} + {1'b0, b};\n      " << n << " = t[" << w << "] ? {" << w
           << "{1'b1}} : t[" << w - 1 << ":0];\n";
      } else if (kind == "usubsat") {
        os << "      t = {1'b0, a} - {1'b0, b};\n      " << n << " = t[" << w << "] ? " << zero
           << " : t[" << w - 1 << ":0];\n";
      } else {
        std::string op = kind == "saddsat" ? " + " : " - ";
        os << "      t = {a[" << w - 1 << "], a}" << op << "{b[" << w - 1 << "], b};\n      if (t["
           << w << "] != t[" << w - 1 << "]) " << n << " = t[" << w << "] ? {1'b1, {" << w - 1
           << "{1'b0}}} : {1'b0, {" << w - 1 << "{1'b1}}};\n      else " << n << " = t[" << w - 1
           << ":0];\n";
      }
      os << "    end\n  endfunction\n";
    }
  }
}

}  // namespace rtlgen
