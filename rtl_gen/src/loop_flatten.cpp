#include "loop_flatten.h"

#include <algorithm>
#include <map>
#include <set>

#include <llvm/Analysis/AssumptionCache.h>
#include <llvm/Analysis/LoopInfo.h>
#include <llvm/Analysis/ScalarEvolution.h>
#include <llvm/Analysis/TargetLibraryInfo.h>
#include <llvm/IR/Constants.h>
#include <llvm/IR/DebugInfoMetadata.h>
#include <llvm/IR/Dominators.h>
#include <llvm/IR/Function.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/IntrinsicInst.h>
#include <llvm/IR/Module.h>
#include <llvm/TargetParser/Triple.h>
#include <llvm/Transforms/Utils/Cloning.h>
#include <llvm/Transforms/Utils/SSAUpdater.h>
#include <llvm/Transforms/Utils/ValueMapper.h>

#include "diagnostics.h"
#include "memory_lowering.h"

namespace rtlgen {
namespace {

constexpr const char* kMarker = "navion_loop_flatten_marker";
constexpr const char* kFlattenAttr = "llvm.loop.navion.flatten";
constexpr const char* kPipelineAttr = "llvm.loop.pipeline.initiationinterval";

bool hasAttr(const llvm::MDNode* id, llvm::StringRef attr) {
  if (!id) return false;
  for (unsigned k = 1; k < id->getNumOperands(); ++k) {
    auto* opt = llvm::dyn_cast_or_null<llvm::MDNode>(id->getOperand(k).get());
    if (!opt || opt->getNumOperands() == 0) continue;
    auto* name = llvm::dyn_cast_or_null<llvm::MDString>(opt->getOperand(0).get());
    if (name && name->getString() == attr) return true;
  }
  return false;
}

// A new distinct loop ID: the source locations of `locs`, the options of
// `options` except `drop`, and `add` when given.
llvm::MDNode* loopId(llvm::LLVMContext& ctx, const llvm::MDNode* locs, const llvm::MDNode* options,
                     llvm::StringRef drop, llvm::MDNode* add = nullptr) {
  llvm::SmallVector<llvm::Metadata*, 8> ops;
  ops.push_back(nullptr);
  if (locs)
    for (unsigned k = 1; k < locs->getNumOperands(); ++k)
      if (llvm::isa_and_nonnull<llvm::DILocation>(locs->getOperand(k).get()))
        ops.push_back(locs->getOperand(k).get());
  if (options)
    for (unsigned k = 1; k < options->getNumOperands(); ++k) {
      llvm::Metadata* op = options->getOperand(k).get();
      if (llvm::isa_and_nonnull<llvm::DILocation>(op)) continue;
      auto* opt = llvm::dyn_cast_or_null<llvm::MDNode>(op);
      auto* name = opt && opt->getNumOperands()
                       ? llvm::dyn_cast_or_null<llvm::MDString>(opt->getOperand(0).get())
                       : nullptr;
      if (name && name->getString() == drop) continue;
      ops.push_back(op);
    }
  if (add) ops.push_back(add);
  llvm::MDNode* id = llvm::MDNode::getDistinct(ctx, ops);
  id->replaceOperandWith(0, id);
  return id;
}

bool isNoOp(const llvm::Instruction& inst) {
  if (llvm::isa<llvm::DbgInfoIntrinsic>(inst)) return true;
  if (auto* ii = llvm::dyn_cast<llvm::IntrinsicInst>(&inst)) return ii->isLifetimeStartOrEnd();
  return false;
}

// What between the loops stops the nest from being perfect, or "".
std::string sideEffectIn(const std::vector<llvm::BasicBlock*>& blocks) {
  for (llvm::BasicBlock* bb : blocks)
    for (llvm::Instruction& inst : *bb) {
      if (isNoOp(inst) || inst.isTerminator()) continue;
      if (isMemoryLoad(&inst) || isMemoryStore(&inst) || inst.mayReadOrWriteMemory() ||
          inst.mayHaveSideEffects())
        return "code between the loops accesses memory or calls a function (" + locationOf(&inst) +
               "), so the nest is not perfect; move it into the inner loop or out of the nest";
    }
  return "";
}

class Flattener {
 public:
  Flattener(llvm::Function& f, llvm::Loop* outer, llvm::ScalarEvolution& se)
      : f_(f), O_(outer), se_(se) {}

  // "" when flattened; the reason otherwise (the IR is then unchanged).
  std::string run(int64_t& tripOut) {
    if (O_->getSubLoops().empty()) return "it contains no inner loop";
    if (O_->getSubLoops().size() > 1)
      return "it contains " + std::to_string(O_->getSubLoops().size()) +
             " loops one after the other, so the nest is not perfect";
    I_ = O_->getSubLoops()[0];
    if (!I_->getSubLoops().empty())
      return "its inner loop contains another loop; only two-deep nests are flattened";
    OH_ = O_->getHeader();
    IH_ = I_->getHeader();
    OL_ = O_->getLoopLatch();
    IL_ = I_->getLoopLatch();
    OPre_ = O_->getLoopPredecessor();
    if (!OL_ || !IL_) return "a loop of the nest has several back edges (continue)";
    if (!OPre_) return "the outer loop is entered from several places";
    if (O_->getExitingBlock() != OL_ || I_->getExitingBlock() != IL_)
      return "a loop of the nest leaves from more than one place (break or return inside)";
    auto* obr = llvm::dyn_cast<llvm::BranchInst>(OL_->getTerminator());
    auto* ibr = llvm::dyn_cast<llvm::BranchInst>(IL_->getTerminator());
    if (!obr || !ibr || !obr->isConditional() || !ibr->isConditional())
      return "a loop of the nest does not end in a two-way test";
    if (obr->getSuccessor(0) != OH_ && obr->getSuccessor(1) != OH_)
      return "the outer loop is not in rotated form";
    if (ibr->getSuccessor(0) != IH_ && ibr->getSuccessor(1) != IH_)
      return "the inner loop is not in rotated form";
    OExit_ = obr->getSuccessor(obr->getSuccessor(0) == OH_ ? 1 : 0);
    llvm::BasicBlock* t1 = ibr->getSuccessor(ibr->getSuccessor(0) == IH_ ? 1 : 0);
    unsigned tc = se_.getSmallConstantTripCount(I_);
    if (tc == 0)
      return "the inner loop's trip count is not a compile-time constant (its bound is a run-time "
             "value or changes "
             "with the outer loop), so the nest is not perfect";
    tripOut = tc;
    // H: the straight line from the outer header into the inner loop.
    for (llvm::BasicBlock* bb = OH_; bb != IH_;) {
      if (I_->contains(bb) || !O_->contains(bb) || std::count(H_.begin(), H_.end(), bb))
        return "the inner loop is not entered straight from the outer loop's header";
      if (bb != OH_ && !bb->getSinglePredecessor())
        return "control flow joins between the loops, so the nest is not perfect";
      H_.push_back(bb);
      auto* br = llvm::dyn_cast<llvm::BranchInst>(bb->getTerminator());
      if (!br || br->isConditional())
        return "the inner loop is entered conditionally (a zero-trip test or an if between the "
               "loops), so the nest is not perfect";
      bb = br->getSuccessor(0);
    }
    // T: the straight line from the inner loop's exit to the outer latch.
    for (llvm::BasicBlock* bb = t1;;) {
      if (I_->contains(bb) || !O_->contains(bb) || std::count(T_.begin(), T_.end(), bb) ||
          bb == OH_)
        return "the code after the inner loop is not a straight line to the outer loop's latch";
      if (!bb->getSinglePredecessor())
        return "control flow joins between the loops, so the nest is not perfect";
      T_.push_back(bb);
      if (bb == OL_) break;
      auto* br = llvm::dyn_cast<llvm::BranchInst>(bb->getTerminator());
      if (!br || br->isConditional())
        return "the code after the inner loop branches, so the nest is not perfect";
      bb = br->getSuccessor(0);
    }
    if (H_.size() + T_.size() + I_->getNumBlocks() != O_->getNumBlocks())
      return "the outer loop has blocks outside the straight lines around the inner loop";
    if (IH_->getSinglePredecessor() || llvm::pred_size(IH_) != 2)
      return "the inner loop is entered from several places";
    if (std::string why = sideEffectIn(H_); !why.empty()) return why;
    if (std::string why = sideEffectIn(T_); !why.empty()) return why;
    for (llvm::PHINode& p : OH_->phis()) {
      llvm::Value* next = p.getIncomingValueForBlock(OL_);
      if (auto* q = llvm::dyn_cast<llvm::PHINode>(next); q && q->getParent() == OH_)
        return "values of the outer loop rotate through each other (" + locationOf(&p) + ")";
    }
    transform();
    return "";
  }

 private:
  void transform() {
    llvm::LLVMContext& ctx = f_.getContext();
    auto* obr = llvm::cast<llvm::BranchInst>(OL_->getTerminator());
    auto* ibr = llvm::cast<llvm::BranchInst>(IL_->getTerminator());
    llvm::MDNode* outerId = O_->getLoopID();
    llvm::MDNode* innerId = I_->getLoopID();
    llvm::BasicBlock* hLast = H_.back();
    std::set<llvm::BasicBlock*> hSet(H_.begin(), H_.end()), tSet(T_.begin(), T_.end());

    llvm::BasicBlock* wrap = llvm::BasicBlock::Create(ctx, "flat.next_row", &f_);
    llvm::BasicBlock* latch = llvm::BasicBlock::Create(ctx, "flat.latch", &f_);
    // H for the next row: a copy entered from the wrap block.
    llvm::ValueToValueMapTy vmap;
    for (llvm::PHINode& p : OH_->phis()) vmap[&p] = &p;
    std::vector<llvm::BasicBlock*> hc;
    for (llvm::BasicBlock* b : H_) {
      llvm::BasicBlock* nb = llvm::BasicBlock::Create(ctx, b->getName() + ".flat", &f_);
      vmap[b] = nb;
      hc.push_back(nb);
    }
    for (size_t k = 0; k < H_.size(); ++k)
      for (llvm::Instruction& inst : *H_[k]) {
        if (k == 0 && llvm::isa<llvm::PHINode>(inst)) continue;
        llvm::Instruction* ni = inst.clone();
        if (inst.hasName()) ni->setName(inst.getName() + ".flat");
        ni->insertInto(hc[k], hc[k]->end());
        vmap[&inst] = ni;
      }
    for (llvm::BasicBlock* nb : hc)
      for (llvm::Instruction& inst : *nb)
        llvm::RemapInstruction(&inst, vmap,
                               llvm::RF_IgnoreMissingLocals | llvm::RF_NoModuleLevelChanges);
    hc.back()->getTerminator()->setSuccessor(0, latch);
    llvm::BranchInst::Create(hc.front(), wrap)->setDebugLoc(obr->getDebugLoc());

    // The outer latch goes on into the wrap block or leaves through the new
    // latch; the inner latch continues through the new latch.
    obr->setSuccessor(obr->getSuccessor(0) == OH_ ? 0 : 1, wrap);
    obr->setSuccessor(obr->getSuccessor(0) == wrap ? 1 : 0, latch);
    ibr->setSuccessor(ibr->getSuccessor(0) == IH_ ? 0 : 1, latch);
    obr->setMetadata(llvm::LLVMContext::MD_loop, nullptr);
    ibr->setMetadata(llvm::LLVMContext::MD_loop, nullptr);

    llvm::IRBuilder<> lb(latch);
    lb.SetCurrentDebugLocation(ibr->getDebugLoc());
    auto mapped = [&](llvm::Value* v) -> llvm::Value* {
      auto it = vmap.find(v);
      return it == vmap.end() ? v : static_cast<llvm::Value*>(it->second);
    };
    std::vector<std::pair<llvm::PHINode*, llvm::PHINode*>> inner;
    for (llvm::PHINode& q : IH_->phis()) {
      llvm::PHINode* m = lb.CreatePHI(q.getType(), 3, q.getName() + ".flat");
      m->addIncoming(q.getIncomingValueForBlock(IL_), IL_);
      m->addIncoming(mapped(q.getIncomingValueForBlock(hLast)), hc.back());
      m->addIncoming(llvm::PoisonValue::get(q.getType()), OL_);
      inner.push_back({&q, m});
    }
    for (auto [q, m] : inner) {
      int idx = q->getBasicBlockIndex(IL_);
      q->setIncomingBlock(unsigned(idx), latch);
      q->setIncomingValue(unsigned(idx), m);
    }
    llvm::PHINode* done = lb.CreatePHI(lb.getInt1Ty(), 3, "flat.done");
    done->addIncoming(lb.getFalse(), IL_);
    done->addIncoming(lb.getFalse(), hc.back());
    done->addIncoming(lb.getTrue(), OL_);
    llvm::BranchInst* back = lb.CreateCondBr(done, OExit_, IH_);
    for (llvm::PHINode& p : OExit_->phis()) p.replaceIncomingBlockWith(OL_, latch);
    const bool innerPipelined = hasAttr(innerId, kPipelineAttr);
    back->setMetadata(llvm::LLVMContext::MD_loop,
                      loopId(ctx, outerId, innerPipelined ? innerId : outerId, kFlattenAttr));

    // SSA repair. Values of H: the entry's and the copy's. First, so that an
    // outer phi's next value computed in H (the row counter's increment in the
    // header) is read as the current row's, not the first row's.
    for (llvm::BasicBlock* b : H_)
      for (llvm::Instruction& inst : *b) {
        if (inst.getType()->isVoidTy()) continue;
        if (b == OH_ && llvm::isa<llvm::PHINode>(inst)) continue;  // the outer phis: below
        std::vector<llvm::Use*> uses;
        for (llvm::Use& u : inst.uses()) {
          auto* user = llvm::cast<llvm::Instruction>(u.getUser());
          auto* phi = llvm::dyn_cast<llvm::PHINode>(user);
          if (!hSet.count(user->getParent()) ||
              (phi && phi->getParent() == OH_ && phi->getIncomingBlock(u) == OL_))
            uses.push_back(&u);
        }
        if (uses.empty()) continue;
        llvm::SSAUpdater up;
        up.Initialize(inst.getType(), inst.getName());
        up.AddAvailableValue(hLast, &inst);
        up.AddAvailableValue(hc.back(), mapped(&inst));
        for (llvm::Use* u : uses) up.RewriteUse(*u);
      }
    // The outer header's phis: the initial value on entry, the next row's
    // value after the wrap block.
    std::vector<llvm::PHINode*> outerPhis;
    for (llvm::PHINode& p : OH_->phis()) outerPhis.push_back(&p);
    for (llvm::PHINode* p : outerPhis) {
      llvm::Value* init = p->getIncomingValueForBlock(OPre_);
      llvm::Value* next = p->getIncomingValueForBlock(OL_);
      p->removeIncomingValue(OL_, false);
      llvm::SSAUpdater up;
      up.Initialize(p->getType(), p->getName());
      up.AddAvailableValue(OPre_, init);
      up.AddAvailableValue(wrap, next);
      std::vector<llvm::Use*> uses;
      for (llvm::Use& u : p->uses()) uses.push_back(&u);
      for (llvm::Use* u : uses) up.RewriteUse(*u);
      p->eraseFromParent();
    }
    // Values of T used where T no longer dominates (after the loop).
    std::set<llvm::BasicBlock*> tDominated(tSet);
    tDominated.insert(wrap);
    tDominated.insert(hc.begin(), hc.end());
    for (llvm::BasicBlock* b : T_)
      for (llvm::Instruction& inst : *b) {
        if (inst.getType()->isVoidTy()) continue;
        std::vector<llvm::Use*> uses;
        for (llvm::Use& u : inst.uses()) {
          auto* user = llvm::cast<llvm::Instruction>(u.getUser());
          if (auto* phi = llvm::dyn_cast<llvm::PHINode>(user)) {
            if (!tDominated.count(phi->getIncomingBlock(u))) uses.push_back(&u);
          } else if (!tDominated.count(user->getParent())) {
            uses.push_back(&u);
          }
        }
        if (uses.empty()) continue;
        llvm::SSAUpdater up;
        up.Initialize(inst.getType(), inst.getName());
        up.AddAvailableValue(b, &inst);
        for (llvm::Use* u : uses) up.RewriteUse(*u);
      }
  }

  llvm::Function& f_;
  llvm::Loop* O_;
  llvm::ScalarEvolution& se_;
  llvm::Loop* I_ = nullptr;
  llvm::BasicBlock *OH_ = nullptr, *IH_ = nullptr, *OL_ = nullptr, *IL_ = nullptr, *OPre_ = nullptr,
                   *OExit_ = nullptr;
  std::vector<llvm::BasicBlock*> H_, T_;
};

}  // namespace

void encodeFlattenMarkers(llvm::Module& module) {
  llvm::Function* marker = module.getFunction(kMarker);
  if (!marker) return;
  llvm::LLVMContext& ctx = module.getContext();
  std::map<llvm::Function*, std::vector<llvm::CallInst*>> byFunction;
  for (llvm::User* u : marker->users())
    if (auto* call = llvm::dyn_cast<llvm::CallInst>(u))
      byFunction[call->getFunction()].push_back(call);
  llvm::MDNode* flag = llvm::MDNode::get(ctx, {llvm::MDString::get(ctx, kFlattenAttr)});
  for (auto& [fn, calls] : byFunction) {
    llvm::DominatorTree dt(*fn);
    llvm::LoopInfo li(dt);
    std::vector<std::pair<llvm::Loop*, llvm::CallInst*>> marked;
    for (llvm::CallInst* call : calls) {
      // The loop that follows: the first loop header reached from the marker
      // through blocks with one successor.
      llvm::Loop* target = nullptr;
      llvm::BasicBlock* bb = call->getParent();
      for (int step = 0; step < 8 && bb; ++step) {
        if (step > 0 && li.isLoopHeader(bb)) {
          target = li.getLoopFor(bb);
          break;
        }
        bb = bb->getSingleSuccessor();
      }
      if (!target)
        fail(call,
             "NAVION_FLATTEN is not followed by a loop; write it on the line right before the "
             "outer loop of the nest");
      marked.push_back({target, call});
    }
    for (auto [loop, call] : marked) {
      if (!hasAttr(loop->getLoopID(), kFlattenAttr))
        loop->setLoopID(loopId(ctx, loop->getLoopID(), loop->getLoopID(), "", flag));
      call->eraseFromParent();
    }
  }
  if (marker->use_empty()) marker->eraseFromParent();
}

std::vector<FlattenNote> flattenLoops(llvm::Function& top) {
  std::vector<FlattenNote> notes;
  llvm::LLVMContext& ctx = top.getContext();
  for (;;) {
    llvm::DominatorTree dt(top);
    llvm::LoopInfo li(dt);
    llvm::TargetLibraryInfoImpl tlii(llvm::Triple(top.getParent()->getTargetTriple()));
    llvm::TargetLibraryInfo tli(tlii);
    llvm::AssumptionCache ac(top);
    llvm::ScalarEvolution se(top, tli, ac, dt, li);
    llvm::Loop* outer = nullptr;
    for (llvm::Loop* l : li.getLoopsInPreorder())
      if (hasAttr(l->getLoopID(), kFlattenAttr)) {
        outer = l;
        break;
      }
    if (!outer) break;
    FlattenNote note;
    llvm::DebugLoc start = outer->getStartLoc();
    note.location = start ? locationOf(start) : locationOf(outer->getHeader()->getTerminator());
    note.name = labelAbove(start);
    llvm::MDNode* id = outer->getLoopID();
    Flattener fl(top, outer, se);
    note.reason = fl.run(note.innerTripCount);
    note.flattened = note.reason.empty();
    if (!note.flattened) outer->setLoopID(loopId(ctx, id, id, kFlattenAttr));
    notes.push_back(note);
  }
  return notes;
}

std::string flattenNoteText(const FlattenNote& n) {
  std::string s =
      n.location + ": note: loop" + (n.name.empty() ? std::string() : " '" + n.name + "'");
  if (!n.flattened) return s + " not flattened: " + n.reason;
  return s + " flattened with its inner loop (" + std::to_string(n.innerTripCount) +
         " iterations per row) into one loop";
}

}  // namespace rtlgen
