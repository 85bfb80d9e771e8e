// Multiplies by constants as shifts and adds: the rewritten code evaluated
// on APInt against x * C (modulo 2^W), the number of adders against the
// constant's non-adjacent form.
#include "mul_by_constant.h"

#include <gtest/gtest.h>

#include <map>
#include <random>

#include <llvm/IR/Constants.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/LLVMContext.h>
#include <llvm/IR/Module.h>
#include <llvm/IR/Verifier.h>

namespace rtlgen {
namespace {

struct Lowered {
  llvm::LLVMContext ctx;
  std::unique_ptr<llvm::Module> m = std::make_unique<llvm::Module>("t", ctx);
  llvm::Function* f = nullptr;
  int rewritten = 0;
  int adders = 0;  // add / sub / neg
  int mults = 0;
};

std::unique_ptr<Lowered> lower(unsigned w, const llvm::APInt& c, bool constFirst = false) {
  auto l = std::make_unique<Lowered>();
  llvm::Type* t = llvm::IntegerType::get(l->ctx, w);
  l->f = llvm::Function::Create(llvm::FunctionType::get(t, {t}, false),
                                llvm::Function::ExternalLinkage, "f", *l->m);
  llvm::IRBuilder<> b(llvm::BasicBlock::Create(l->ctx, "e", l->f));
  llvm::Value* k = llvm::ConstantInt::get(t, c);
  llvm::Value* x = l->f->getArg(0);
  // CreateMul would fold nothing here (x is not a constant).
  b.CreateRet(constFirst ? b.CreateMul(k, x) : b.CreateMul(x, k));
  l->rewritten = lowerMultipliesByConstants(*l->f);
  EXPECT_FALSE(llvm::verifyFunction(*l->f, &llvm::errs()));
  for (llvm::Instruction& i : l->f->getEntryBlock()) {
    if (i.getOpcode() == llvm::Instruction::Add || i.getOpcode() == llvm::Instruction::Sub)
      ++l->adders;
    if (i.getOpcode() == llvm::Instruction::Mul) ++l->mults;
  }
  return l;
}

llvm::APInt operand(llvm::Value* v, const std::map<llvm::Value*, llvm::APInt>& vals) {
  if (auto* c = llvm::dyn_cast<llvm::ConstantInt>(v)) return c->getValue();
  return vals.at(v);
}

// The straight-line function on one argument value.
llvm::APInt evaluate(llvm::Function& f, const llvm::APInt& x) {
  std::map<llvm::Value*, llvm::APInt> vals;
  vals.emplace(f.getArg(0), x);
  for (llvm::Instruction& i : f.getEntryBlock()) {
    if (auto* r = llvm::dyn_cast<llvm::ReturnInst>(&i)) return operand(r->getReturnValue(), vals);
    llvm::APInt a = operand(i.getOperand(0), vals), b = operand(i.getOperand(1), vals);
    switch (i.getOpcode()) {
      case llvm::Instruction::Add:
        vals.emplace(&i, a + b);
        break;
      case llvm::Instruction::Sub:
        vals.emplace(&i, a - b);
        break;
      case llvm::Instruction::Mul:
        vals.emplace(&i, a * b);
        break;
      case llvm::Instruction::Shl:
        vals.emplace(&i, a.shl(b));
        break;
      default:
        ADD_FAILURE() << "unexpected instruction " << i.getOpcodeName();
        return llvm::APInt(x.getBitWidth(), 0);
    }
  }
  ADD_FAILURE() << "no return";
  return x;
}

// Non-zero digits of the non-adjacent form, by the closed form (bit i of
// (n >> 1) ^ (n + (n >> 1)) is set where digit i is non-zero); digits at
// position W and above vanish modulo 2^W.
unsigned nafWeight(const llvm::APInt& c) {
  const unsigned w = c.getBitWidth();
  const llvm::APInt n = c.zext(w + 2);
  const llvm::APInt half = n.lshr(1);
  return ((half ^ (n + half)).trunc(w)).countPopulation();
}

TEST(MulByConstant, EveryTwelveBitConstantIsExact) {
  std::mt19937 rng(61);
  int lowered = 0;
  for (uint64_t c = 0; c < 4096; ++c) {
    const llvm::APInt k(12, c);
    auto l = lower(12, k, c % 2 == 0);
    const unsigned weight = nafWeight(k);
    if (c != 0 && weight <= kMaxConstMulTerms) {
      ASSERT_EQ(l->rewritten, 1) << "c=" << c << " weight " << weight;
      EXPECT_EQ(l->mults, 0) << c;
      // weight - 1 adders, one more when every digit is negative (0 - sum).
      EXPECT_LE(l->adders, int(weight)) << "c=" << c;
      ++lowered;
    } else {
      EXPECT_EQ(l->rewritten, 0) << "c=" << c << " weight " << weight;
    }
    for (int r = 0; r < 6; ++r) {
      const llvm::APInt x(12, r == 0 ? 0 : r == 1 ? 4095 : r == 2 ? 2048 : rng() & 4095);
      ASSERT_EQ(evaluate(*l->f, x), x * k) << "c=" << c << " x=" << x.getZExtValue();
    }
  }
  std::printf("%d of 4096 12-bit constants lowered to shifts and adds\n", lowered);
  EXPECT_GT(lowered, 1000);
}

TEST(MulByConstant, WideConstantsAndTheirDigitCount) {
  std::mt19937_64 rng(62);
  const uint64_t cases[] = {
      3,   5,      7, 0xffffffffull, 0x80000001ull, 0x7fffffffull, 0xfffffffdull, 0x9e3779b1ull,
      255, 0x10001};
  for (unsigned w : {8u, 16u, 32u, 64u, 100u}) {
    for (uint64_t c : cases) {
      const llvm::APInt k(w, c);
      auto l = lower(w, k);
      EXPECT_EQ(l->rewritten == 1, !k.isZero() && nafWeight(k) <= kMaxConstMulTerms)
          << "w=" << w << " c=" << c;
      for (int r = 0; r < 50; ++r) {
        llvm::APInt x(w, rng());
        if (w > 64) x = x.shl(36) ^ llvm::APInt(w, rng());
        ASSERT_EQ(evaluate(*l->f, x), x * k) << "w=" << w << " c=" << c;
      }
    }
  }
  // The golden-ratio hash constant keeps its multiplier (many digits).
  EXPECT_EQ(lower(32, llvm::APInt(32, 0x9e3779b1u))->mults, 1);
  // -1 is one digit: a negation.
  auto neg = lower(32, llvm::APInt(32, 0xffffffffu));
  EXPECT_EQ(neg->rewritten, 1);
  EXPECT_EQ(neg->adders, 1);
}

}  // namespace
}  // namespace rtlgen
