// Expression printing: the exact Verilog text of operations of a small IR
// function, with operands referenced by their IR names.
#include "expr_printer.h"

#include <fstream>
#include <map>
#include <sstream>

#include <gtest/gtest.h>

#include <llvm/IR/Constants.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>

#include "cdfg.h"
#include "frontend.h"

namespace rtlgen {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in) << "cannot read " << path;
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

TEST(ExprPrinter, OperationsOfAnIrFunction) {
  llvm::LLVMContext ctx;
  std::unique_ptr<llvm::Module> m =
      parseIrText(readFile(std::string(RTL_GEN_PASSES_DIR) + "/verilog/ops.ll"), ctx);
  ASSERT_TRUE(m);
  llvm::Function* fn = m->getFunction("ops");
  ASSERT_NE(fn, nullptr);
  const Cdfg g = buildCdfg(*fn);
  // Operands by name; constants as sized literals.
  const OperandRef ref = [](const llvm::Value* v) {
    if (auto* ci = llvm::dyn_cast<llvm::ConstantInt>(v)) return verilogLiteral(ci->getValue());
    return v->getName().str();
  };
  ExprPrinter p;
  std::map<std::string, std::string> text;
  for (const CdfgBlock& b : g.blocks)
    for (const CdfgOp& op : b.ops)
      if (op.width && op.kind != OpKind::Ret)
        text[op.inst->getName().str()] = p.expression(op, ref);
  const std::map<std::string, std::string> expected = {
      {"sum", "a + b"},
      {"lt", "$signed(a) < $signed(b)"},
      {"wide", "{{24{c[7]}}, c}"},
      {"zwide", "{24'd0, c}"},
      {"low", "a[7:0]"},
      {"pick", "lt ? sum : 32'h7"},
      {"lz", "f_ctlz_32(pick)"},
      {"sw", "{lz[7:0], lz[15:8], lz[23:16], lz[31:24]}"},
      {"shr", "$signed(sw) >>> 32'h3"},
      {"r0", "shr ^ wide"},
      {"r1", "r0 + zwide"},
      {"lw", "{24'd0, low}"},
      {"r", "r1 | lw"},
  };
  for (const auto& [name, want] : expected) {
    ASSERT_TRUE(text.count(name)) << "no operation %" << name << " in the CDFG";
    EXPECT_EQ(text.at(name), want) << "%" << name;
  }
  EXPECT_EQ(text.size(), expected.size());

  // The one helper the expressions call, printed once.
  const std::set<std::pair<std::string, unsigned>> helpers = {{"ctlz", 32}};
  EXPECT_EQ(p.helpers(), helpers);
  std::ostringstream fns;
  p.emitHelpers(fns);
  EXPECT_EQ(fns.str().rfind("  function automatic [31:0] f_ctlz_32(input [31:0] x);\n", 0), 0u)
      << fns.str();
  EXPECT_EQ(fns.str().find("endfunction"), fns.str().rfind("endfunction"));
}

TEST(ExprPrinter, LiteralsAndBitSelects) {
  EXPECT_EQ(verilogLiteral(llvm::APInt(1, 0)), "1'b0");
  EXPECT_EQ(verilogLiteral(llvm::APInt(12, 0xabc)), "12'habc");
  EXPECT_EQ(verilogRange(1), "");
  EXPECT_EQ(verilogRange(8), "[7:0] ");
  llvm::LLVMContext ctx;
  ExprPrinter p;
  const OperandRef ref = [](const llvm::Value*) { return std::string("x"); };
  llvm::Constant* k = llvm::ConstantInt::get(llvm::Type::getInt32Ty(ctx), 0x12345678);
  EXPECT_EQ(p.bits(k, 15, 8, ref), "8'h56");  // a constant folds
  EXPECT_EQ(valueWidth(k), 32u);
}

}  // namespace
}  // namespace rtlgen
