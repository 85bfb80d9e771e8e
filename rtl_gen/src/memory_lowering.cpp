#include "memory_lowering.h"

#include <map>
#include <numeric>
#include <optional>
#include <set>

#include <llvm/Analysis/ValueTracking.h>
#include <llvm/Support/KnownBits.h>
#include <llvm/IR/Constants.h>
#include <llvm/IR/DebugInfo.h>
#include <llvm/IR/DataLayout.h>
#include <llvm/IR/IRBuilder.h>
#include <llvm/IR/InstIterator.h>
#include <llvm/IR/Instructions.h>
#include <llvm/IR/IntrinsicInst.h>
#include <llvm/IR/Module.h>
#include <llvm/IR/Operator.h>

#include "diagnostics.h"
#include "global_struct_split.h"
#include "naming.h"
#include "struct_param_split.h"
#include "param_partition.h"
#include "pointer_select.h"
#include "write_only_globals.h"

namespace rtlgen {
namespace {

constexpr const char* kLoadPrefix = "navion.load.";
constexpr const char* kStorePrefix = "navion.store.";

std::string describeObject(const llvm::Value* obj) {
  std::string n = sourceName(obj);
  return n.empty() ? std::string("an array") : "'" + n + "'";
}

int64_t floorDiv(int64_t a, int64_t b) {
  int64_t q = a / b;
  if ((a % b != 0) && ((a < 0) != (b < 0))) --q;
  return q;
}

struct Access {
  llvm::Instruction* inst;  // load or store (or a sub-module call: `passed`)
  llvm::Value* pointer;
  llvm::Type* type;
  const llvm::Value* object;
  const MemoryBank* passed = nullptr;  // the callee's port the array is handed to
  unsigned argNo = 0;
};

struct ObjectInfo {
  std::vector<Access*> accesses;
  bool homogeneous = true;
  uint64_t stride = 0;
};

struct PtrIndex {
  llvm::Value* word = nullptr;           // i32 word index
  std::optional<int64_t> residue;        // byte offset within one stride
  llvm::Value* sameResidueAs = nullptr;  // when residue is not known yet (inside a phi cycle)
};

class Lowering {
 public:
  Lowering(llvm::Function& top, const CalleePorts& callees, uint64_t maxBits)
      : top_(top),
        dl_(top.getParent()->getDataLayout()),
        ctx_(top.getContext()),
        callees_(callees),
        maxBits_(maxBits) {}

  MemoryMap run() {
    recordDeclarations();
    stripMarkers();
    removeWriteOnlyGlobals(top_);
    splitMultiArrayAccesses(top_);
    fieldBases_ = splitStructParams(top_);
    for (auto& [base, fb] : fieldBases_) structFieldBases_.insert(base);
    for (auto& [base, fb] : partitionParams(top_))
      fieldBases_[base] = fb;  // banks of partitioned parameters
    collectAccesses();
    for (auto& [obj, info] : objects_) computeStride(obj, info);
    createBanks();
    rewriteAccesses();
    rewritePointerCompares();
    return std::move(map_);
  }

 private:
  llvm::Type* i32() { return llvm::Type::getInt32Ty(ctx_); }

  void stripMarkers() {
    std::vector<llvm::Instruction*> dead;
    for (llvm::Instruction& inst : llvm::instructions(top_)) {
      if (auto* ii = llvm::dyn_cast<llvm::IntrinsicInst>(&inst)) {
        switch (ii->getIntrinsicID()) {
          case llvm::Intrinsic::lifetime_start:
          case llvm::Intrinsic::lifetime_end:
          case llvm::Intrinsic::assume:
          case llvm::Intrinsic::experimental_noalias_scope_decl:
          case llvm::Intrinsic::dbg_declare:
          case llvm::Intrinsic::invariant_start:
          case llvm::Intrinsic::invariant_end:
            dead.push_back(ii);
            break;
          default:
            break;
        }
      }
    }
    for (llvm::Instruction* i : dead) {
      if (!i->use_empty()) i->replaceAllUsesWith(llvm::PoisonValue::get(i->getType()));
      i->eraseFromParent();
    }
  }

  // The one object a pointer points into.
  const llvm::Value* objectOf(llvm::Value* p, llvm::Instruction* user) {
    std::set<llvm::Value*> visiting;
    const llvm::Value* obj = objectOfRec(p, user, visiting);
    if (!obj) fail(user, "cannot tell which array this pointer points into");
    return obj;
  }

  const llvm::Value* objectOfRec(llvm::Value* p, llvm::Instruction* user,
                                 std::set<llvm::Value*>& visiting) {
    if (auto it = objectCache_.find(p); it != objectCache_.end()) return it->second;
    if (!visiting.insert(p).second) return nullptr;  // a cycle through phis
    const llvm::Value* result = nullptr;
    if (llvm::isa<llvm::Argument>(p) || llvm::isa<llvm::AllocaInst>(p) ||
        llvm::isa<llvm::GlobalVariable>(p) || fieldBases_.count(p)) {
      result = p;
    } else if (auto* gep = llvm::dyn_cast<llvm::GEPOperator>(p)) {
      result = objectOfRec(gep->getPointerOperand(), user, visiting);
    } else if (auto* op = llvm::dyn_cast<llvm::Operator>(p);
               op && (op->getOpcode() == llvm::Instruction::BitCast ||
                      op->getOpcode() == llvm::Instruction::AddrSpaceCast)) {
      result = objectOfRec(op->getOperand(0), user, visiting);
    } else if (llvm::isa<llvm::PHINode>(p) || llvm::isa<llvm::SelectInst>(p)) {
      auto* inst = llvm::cast<llvm::Instruction>(p);
      unsigned first = llvm::isa<llvm::SelectInst>(p) ? 1 : 0;
      for (unsigned i = first; i < inst->getNumOperands(); ++i) {
        const llvm::Value* o = objectOfRec(inst->getOperand(i), user, visiting);
        if (!o) continue;
        if (result && o != result) {
          fail(inst, "this pointer may point into " + describeObject(result) + " or " +
                         describeObject(o) + "; a pointer must always point into the same array");
        }
        result = o;
      }
    } else if (llvm::isa<llvm::ConstantPointerNull>(p)) {
      fail(user, "dereferencing a null pointer is not synthesizable");
    } else if (llvm::isa<llvm::IntToPtrInst>(p) || llvm::isa<llvm::ConstantExpr>(p)) {
      fail(user, "integer-to-pointer casts are not synthesizable");
    } else if (llvm::isa<llvm::LoadInst>(p)) {
      fail(user,
           "pointers stored in memory (pointer tables, linked structures) are not synthesizable");
    } else if (llvm::isa<llvm::UndefValue>(p)) {
      fail(user, "this access uses an uninitialized pointer");
    } else {
      fail(user, "this pointer cannot be traced back to an array");
    }
    visiting.erase(p);
    if (result) objectCache_[p] = result;
    return result;
  }

  void collectAccesses() {
    for (llvm::Instruction& inst : llvm::instructions(top_)) {
      if (auto* ld = llvm::dyn_cast<llvm::LoadInst>(&inst)) {
        accesses_.push_back({ld, ld->getPointerOperand(), ld->getType(), nullptr});
      } else if (auto* st = llvm::dyn_cast<llvm::StoreInst>(&inst)) {
        if (st->getValueOperand()->getType()->isPointerTy()) {
          fail(st, "storing a pointer in memory is not synthesizable");
        }
        accesses_.push_back(
            {st, st->getPointerOperand(), st->getValueOperand()->getType(), nullptr});
      } else if (auto* call = llvm::dyn_cast<llvm::CallInst>(&inst);
                 call && call->getCalledFunction() && !call->getCalledFunction()->isDeclaration() &&
                 call->getCalledFunction()->hasFnAttribute(llvm::Attribute::NoInline)) {
        collectPassedArrays(call);
      } else if (llvm::isa<llvm::PtrToIntInst>(inst)) {
        fail(&inst, "pointer-to-integer casts are not synthesizable");
      } else if (auto* ret = llvm::dyn_cast<llvm::ReturnInst>(&inst);
                 ret && ret->getReturnValue() && ret->getReturnValue()->getType()->isPointerTy()) {
        fail(&inst, "returning a pointer from the top function is not synthesizable");
      }
    }
    for (Access& a : accesses_) {
      if (!a.type->isIntegerTy()) {
        fail(a.inst, "a memory access of a non-integer type is not synthesizable here");
      }
      if (llvm::cast<llvm::Instruction>(a.inst)->isVolatile()) {
        // volatile is accepted: every access is performed in program order anyway
      }
      a.object = objectOf(a.pointer, a.inst);
      ObjectInfo& info = objects_[a.object];
      if (!info.accesses.empty() && info.accesses.front()->type != a.type) info.homogeneous = false;
      info.accesses.push_back(&a);
      objectOrder_.insert({a.object, objectOrder_.size()});
    }
  }

  // The arrays a sub-module call takes: one access per array, of the type of
  // the callee's port words, so that the array gets a bank of that shape.
  void collectPassedArrays(llvm::CallInst* call) {
    llvm::Function* callee = call->getCalledFunction();
    auto ports = callees_.find(callee->getName().str());
    for (unsigned a = 0; a < call->arg_size(); ++a) {
      llvm::Value* p = call->getArgOperand(a);
      if (!p->getType()->isPointerTy()) continue;
      const MemoryBank* port = nullptr;
      int n = 0;
      if (ports != callees_.end())
        for (const MemoryBank& b : ports->second)
          if (b.argIndex == int(a)) {
            port = &b;
            ++n;
          }
      if (const std::vector<FieldEntry> entries = fieldEntries(call, a); !entries.empty()) {
        // A struct argument split into one global per field (navion.fields).
        for (const MemoryBank& b : ports->second) {
          if (b.argIndex != int(a)) continue;
          // A port per field (the callee split its struct parameter), or the
          // callee's bank at one byte of a single struct (its parameter held
          // as one struct with lanes): the caller's field at that byte.
          uint64_t spanEnd = 0;
          for (const FieldEntry& x : entries) spanEnd = std::max(spanEnd, x.offset + x.bytes);
          const FieldEntry* e = nullptr;
          for (const FieldEntry& x : entries)
            if (x.offset == b.residue) e = &x;
          // A callee that holds the struct as one memory of words (it reads a
          // single field, or its fields are of one size) addresses every field
          // through one port: no one field's array can serve it.
          const bool perField = b.structField && b.residue == b.fieldOffset;
          const bool oneStruct =
              (b.stride == 0 || b.stride >= spanEnd) && e && e->bytes >= b.storeBytes;
          if (!e || b.dualPort || !(perField || oneStruct)) {
            std::string held;
            for (const FieldEntry& x : entries)
              held += (held.empty() ? "" : ", ") + std::to_string(x.offset);
            fail(call, "the call to " + sourceName(callee) + " hands over parameter " +
                           std::to_string(a + 1) + ", which the callee reads as a memory of " +
                           std::to_string(b.width) + "-bit words at byte " +
                           std::to_string(b.residue) +
                           (b.stride ? " every " + std::to_string(b.stride) + " bytes" : "") +
                           ", while the caller holds it as one array per field (at bytes " + held +
                           "); a sub-module takes whole arrays of one word" +
                           (b.structField ? ""
                                          : " (the callee keeps the struct as one memory: it "
                                            "reads one field, or fields of one size; hand it "
                                            "the fields it reads instead)"));
          }
          accesses_.push_back(
              {call, e->global, llvm::IntegerType::get(ctx_, b.width), nullptr, &b, a});
        }
        continue;
      }
      if (n == 0) {
        // The callee never dereferences it.
        call->setArgOperand(
            a, llvm::ConstantPointerNull::get(llvm::cast<llvm::PointerType>(p->getType())));
        continue;
      }
      if (n > 1 || port->residue != 0 || port->dualPort)
        fail(call, "the call to " + sourceName(callee) + " hands over parameter " +
                       std::to_string(a + 1) +
                       ", which the callee accesses as several memories (a struct array or a "
                       "dual port); a sub-module takes arrays of one word (byte lanes allowed)");
      accesses_.push_back({call, p, llvm::IntegerType::get(ctx_, port->width), nullptr, port, a});
    }
  }

  struct FieldEntry {
    uint64_t offset;  // in the callee's pointee
    uint64_t bytes;
    llvm::Value* global;
  };

  // The navion.fields entries of argument `a` (global_struct_split.h).
  static std::vector<FieldEntry> fieldEntries(llvm::CallInst* call, unsigned a) {
    std::vector<FieldEntry> out;
    auto bu = call->getOperandBundle(kFieldsBundle);
    if (!bu) return out;
    for (size_t e = 0; (e + 1) * kFieldsEntry <= bu->Inputs.size(); ++e) {
      const llvm::Use* in = &bu->Inputs[e * kFieldsEntry];
      if (llvm::cast<llvm::ConstantInt>(in[0])->getZExtValue() != a) continue;
      out.push_back({llvm::cast<llvm::ConstantInt>(in[1])->getZExtValue(),
                     llvm::cast<llvm::ConstantInt>(in[2])->getZExtValue(), in[3].get()});
    }
    return out;
  }

  // A GEP's offset is "final" when it is only dereferenced; pointer
  // arithmetic that is carried on (phis, selects, further GEPs) must keep the
  // bank, so its constant part counts toward the stride.
  static bool onlyDereferenced(const llvm::Value* v) {
    for (const llvm::User* u : v->users()) {
      if (auto* ld = llvm::dyn_cast<llvm::LoadInst>(u); ld && ld->getPointerOperand() == v)
        continue;
      if (auto* st = llvm::dyn_cast<llvm::StoreInst>(u); st && st->getPointerOperand() == v)
        continue;
      if (llvm::isa<llvm::ICmpInst>(u)) continue;
      return false;
    }
    return true;
  }

  void computeStride(const llvm::Value* obj, ObjectInfo& info) {
    if (info.homogeneous) {
      info.stride = dl_.getTypeAllocSize(info.accesses.front()->type);
      return;
    }
    uint64_t g = 0;
    auto consider = [&](llvm::GEPOperator* gep) {
      llvm::MapVector<llvm::Value*, llvm::APInt> vars;
      llvm::APInt c(64, 0);
      if (!gep->collectOffset(dl_, 64, vars, c))
        fail(info.accesses.front()->inst, "cannot analyse this address");
      for (auto& [v, scale] : vars) g = std::gcd(g, uint64_t(std::llabs(scale.getSExtValue())));
      if (!onlyDereferenced(gep)) g = std::gcd(g, uint64_t(std::llabs(c.getSExtValue())));
    };
    std::set<llvm::Value*> seen;
    std::vector<llvm::Value*> work;
    for (Access* a : info.accesses) {
      work.push_back(a->pointer);
      // A sub-module steps through the array it is handed by its port's stride.
      if (a->passed && a->passed->stride) g = std::gcd(g, a->passed->stride);
    }
    while (!work.empty()) {
      llvm::Value* p = work.back();
      work.pop_back();
      if (!seen.insert(p).second) continue;
      if (auto* gep = llvm::dyn_cast<llvm::GEPOperator>(p)) {
        consider(gep);
        work.push_back(gep->getPointerOperand());
      } else if (auto* phi = llvm::dyn_cast<llvm::PHINode>(p)) {
        for (llvm::Value* v : phi->incoming_values()) work.push_back(v);
      } else if (auto* sel = llvm::dyn_cast<llvm::SelectInst>(p)) {
        work.push_back(sel->getTrueValue());
        work.push_back(sel->getFalseValue());
      }
    }
    info.stride = g;
    (void)obj;
  }

  uint64_t objectBytes(const llvm::Value* obj) {
    if (auto* a = llvm::dyn_cast<llvm::AllocaInst>(obj)) {
      uint64_t n = llvm::cast<llvm::ConstantInt>(a->getArraySize())->getZExtValue();
      return dl_.getTypeAllocSize(a->getAllocatedType()) * n;
    }
    if (auto* g = llvm::dyn_cast<llvm::GlobalVariable>(obj))
      return dl_.getTypeAllocSize(g->getValueType());
    return 0;
  }

  void serialize(const llvm::Constant* c, uint64_t offset, std::vector<uint8_t>& bytes,
                 const llvm::Value* obj) {
    if (llvm::isa<llvm::ConstantAggregateZero>(c) || llvm::isa<llvm::UndefValue>(c)) return;
    if (auto* ci = llvm::dyn_cast<llvm::ConstantInt>(c)) {
      writeInt(ci->getValue(), offset, bytes);
    } else if (auto* cds = llvm::dyn_cast<llvm::ConstantDataSequential>(c)) {
      uint64_t es = dl_.getTypeAllocSize(cds->getElementType());
      for (unsigned i = 0; i < cds->getNumElements(); ++i) {
        llvm::APInt v = cds->getElementType()->isIntegerTy()
                            ? cds->getElementAsAPInt(i)
                            : cds->getElementAsAPFloat(i).bitcastToAPInt();
        writeInt(v, offset + i * es, bytes);
      }
    } else if (auto* cs = llvm::dyn_cast<llvm::ConstantStruct>(c)) {
      const llvm::StructLayout* sl = dl_.getStructLayout(cs->getType());
      for (unsigned i = 0; i < cs->getNumOperands(); ++i)
        serialize(cs->getOperand(i), offset + sl->getElementOffset(i), bytes, obj);
    } else if (auto* ca = llvm::dyn_cast<llvm::ConstantArray>(c)) {
      uint64_t es = dl_.getTypeAllocSize(ca->getType()->getElementType());
      for (unsigned i = 0; i < ca->getNumOperands(); ++i)
        serialize(ca->getOperand(i), offset + i * es, bytes, obj);
    } else if (auto* cf = llvm::dyn_cast<llvm::ConstantFP>(c)) {
      writeInt(cf->getValueAPF().bitcastToAPInt(), offset, bytes);
    } else {
      throw CompileError(locationOf(&top_) + ": error: the initializer of " + describeObject(obj) +
                         " contains pointers or addresses, which are not synthesizable");
    }
  }

  static void writeInt(const llvm::APInt& v, uint64_t offset, std::vector<uint8_t>& bytes) {
    unsigned nbytes = (v.getBitWidth() + 7) / 8;
    for (unsigned i = 0; i < nbytes && offset + i < bytes.size(); ++i)
      bytes[offset + i] =
          uint8_t(v.extractBitsAsZExtValue(std::min(8u, v.getBitWidth() - i * 8), i * 8));
  }

  // The local arrays' debug variables (before stripMarkers removes them).
  void recordDeclarations() {
    for (llvm::Instruction& inst : llvm::instructions(top_))
      if (auto* d = llvm::dyn_cast<llvm::DbgDeclareInst>(&inst))
        if (auto* a = llvm::dyn_cast_or_null<llvm::AllocaInst>(d->getAddress()))
          declared_[a] = d->getVariable();
  }

  // Where `obj` is declared ("file:line"): its debug variable, else its first access.
  std::string declarationOf(const llvm::Value* obj, const ObjectInfo& info) {
    const llvm::DIVariable* var = nullptr;
    if (auto* g = llvm::dyn_cast<llvm::GlobalVariable>(obj)) {
      llvm::SmallVector<llvm::DIGlobalVariableExpression*, 1> exprs;
      g->getDebugInfo(exprs);
      if (!exprs.empty()) var = exprs.front()->getVariable();
    } else if (auto it = declared_.find(obj); it != declared_.end()) {
      var = it->second;
    }
    if (var && var->getLine() != 0)
      return var->getFilename().str() + ":" + std::to_string(var->getLine());
    return locationOf(info.accesses.front()->inst);
  }

  // The array `obj` fits --max-memory-bits (checked before its contents are built).
  void checkSize(const llvm::Value* obj, const ObjectInfo& info) {
    const uint64_t bytes = objectBytes(obj);
    if (bytes <= maxBits_ / 8) return;
    const bool global = llvm::isa<llvm::GlobalVariable>(obj);
    const std::string bits = bytes <= UINT64_MAX / 8 ? std::to_string(bytes * 8) + " bits"
                                                     : std::to_string(bytes) + " bytes";
    fail(declarationOf(obj, info),
         describeObject(obj) + " holds " + bits + ", more than the limit of " +
             std::to_string(maxBits_) + " bits for one on-chip " + (global ? "memory" : "RAM") +
             "; make it smaller, pass it as a parameter (a memory port), or raise "
             "--max-memory-bits");
  }

  void createBanks() {
    std::vector<std::pair<size_t, const llvm::Value*>> order;
    for (auto& [obj, idx] : objectOrder_) order.push_back({idx, obj});
    std::sort(order.begin(), order.end());
    for (auto& [unused, obj] : order)
      if (!llvm::isa<llvm::Argument>(obj)) checkSize(obj, objects_[obj]);
    NameTable names;
    for (auto& [unused, obj] : order) {
      ObjectInfo& info = objects_[obj];
      std::map<uint64_t, llvm::Type*> fields;  // residue -> type
      std::map<uint64_t, uint64_t> extent;     // residue -> widest access at it, bytes
      bool lanes = false;
      // Sub-modules handed the array may see its words with fewer bits than
      // the caller's widest access in the same slot (a 20-bit port on words
      // copied as 32 bits): the bank keeps the widest, the port its low bits.
      std::map<uint64_t, llvm::Type*> widest;
      for (Access* a : info.accesses) {
        llvm::Type*& w = widest[uint64_t(residueOfFinal(a))];
        if (!w || a->type->getIntegerBitWidth() > w->getIntegerBitWidth()) w = a->type;
      }
      auto narrowPort = [&](Access* a) {
        llvm::Type* w = widest.at(uint64_t(residueOfFinal(a)));
        return a->passed && !a->passed->byteLanes && a->type != w &&
               dl_.getTypeAllocSize(a->type) == dl_.getTypeAllocSize(w);
      };
      for (Access* a : info.accesses) {
        int64_t r = residueOfFinal(a);
        llvm::Type* t = narrowPort(a) ? widest.at(uint64_t(r)) : a->type;
        auto [it, inserted] = fields.insert({uint64_t(r), t});
        if (!inserted && it->second != t) lanes = true;
        // A sub-module that writes the array through byte lanes needs them here.
        if (a->passed && a->passed->byteLanes) lanes = true;
        uint64_t& e = extent[uint64_t(r)];
        e = std::max<uint64_t>(e, dl_.getTypeStoreSize(a->type));
      }
      // Fields must not overlap inside one stride; where they do (bytes of a
      // wider integer, type punning), the object becomes one bank of whole
      // strides accessed through byte lanes.
      uint64_t end = 0;
      for (auto& [r, ty] : fields) {
        if (r < end || (info.stride && r + extent[r] > info.stride)) lanes = true;
        end = std::max<uint64_t>(end, r + extent[r]);
      }
      if (lanes) {
        uint64_t stride = info.stride ? info.stride : objectBytes(obj);
        for (auto& [r, ty] : fields) {
          if (stride == 0 || r + extent[r] > stride) {
            std::string why;
            if (auto* g = llvm::dyn_cast<llvm::GlobalVariable>(obj))
              if (std::string r = splitBlockedReason(*g); !r.empty())
                why = "; it stays one object rather than one memory per field (" + r + ")";
            fail(info.accesses.front()->inst,
                 describeObject(obj) +
                     " is accessed with overlapping element types across elements; "
                     "reinterpreting memory this way is not synthesizable" +
                     why);
          }
        }
        info.stride = stride;
        // The word holds the bytes some access touches (e.g. 3 of a 4-byte _BitInt(20) slot).
        uint64_t used = 0;
        for (auto& [r, ty] : fields) used = std::max<uint64_t>(used, r + extent[r]);
        fields.clear();
        fields[0] = llvm::IntegerType::get(ctx_, unsigned(used * 8));
        laneObjects_.insert(obj);
      }
      auto fb = fieldBases_.find(obj);  // one field of a struct parameter
      const llvm::Value* source = fb != fieldBases_.end() ? fb->second.arg : obj;
      std::string base =
          verilogIdentifier(fb != fieldBases_.end() ? fb->second.name : sourceName(obj), "mem");
      MemoryKind kind = llvm::isa<llvm::Argument>(source) ? MemoryKind::Port
                        : (llvm::isa<llvm::GlobalVariable>(obj) &&
                           llvm::cast<llvm::GlobalVariable>(obj)->isConstant())
                            ? MemoryKind::Rom
                            : MemoryKind::Ram;
      std::vector<uint8_t> initBytes;
      const llvm::GlobalVariable* gv = llvm::dyn_cast<llvm::GlobalVariable>(obj);
      if (gv) {
        if (!gv->hasInitializer()) {
          throw CompileError(locationOf(&top_) + ": error: the global " + describeObject(obj) +
                             " is declared but not defined in the kernel sources");
        }
        initBytes.assign(objectBytes(obj), 0);
        serialize(gv->getInitializer(), 0, initBytes, obj);
      }
      for (auto& [r, ty] : fields) {
        MemoryBank bank;
        bank.id = unsigned(map_.banks.size());
        bank.sourceName = sourceName(source);
        bank.kind = kind;
        if (auto* arg = llvm::dyn_cast<llvm::Argument>(source))
          bank.argIndex = int(arg->getArgNo());
        bank.residue = r + (fb != fieldBases_.end() ? fb->second.offset : 0);
        bank.fieldOffset = fb != fieldBases_.end() ? fb->second.offset : 0;
        bank.structField = structFieldBases_.count(obj) != 0;
        bank.stride =
            fb != fieldBases_.end() && fb->second.hostStride ? fb->second.hostStride : info.stride;
        bank.width = ty->getIntegerBitWidth();
        bank.storeBytes = dl_.getTypeStoreSize(ty);
        bank.byteLanes = lanes;
        uint64_t bytes = objectBytes(obj);
        if (kind != MemoryKind::Port) {
          bank.depth = info.stride ? (bytes - r + info.stride - 1) / info.stride : 1;
          if (bank.depth == 0) bank.depth = 1;
          unsigned aw = 1;
          while ((uint64_t(1) << aw) < bank.depth) ++aw;
          bank.addrWidth = aw;
        }
        bank.name = names.unique(fields.size() > 1 ? base + "_f" + std::to_string(r) : base);
        if (gv) {
          for (uint64_t j = 0; j < bank.depth; ++j) {
            llvm::APInt word(bank.width, 0);
            for (uint64_t b = 0; b < bank.storeBytes; ++b) {
              uint64_t at = j * info.stride + r + b;
              if (at >= initBytes.size() || b * 8 >= bank.width) break;
              unsigned bits = std::min<unsigned>(8, bank.width - unsigned(b * 8));
              word.insertBits(llvm::APInt(8, initBytes[at]).trunc(bits), unsigned(b * 8));
            }
            bank.init.push_back(word);
          }
        }
        bankOf_[{obj, r}] = bank.id;
        map_.banks.push_back(std::move(bank));
      }
    }
  }

  // The residue of an access, from its (final) pointer expression.
  int64_t residueOfFinal(Access* a) {
    PtrIndex idx = build(a->pointer, a->object, a->inst);
    if (!idx.residue)
      fail(a->inst,
           "cannot determine which field of " + describeObject(a->object) + " this access reads");
    return *idx.residue;
  }

  llvm::Value* toI32(llvm::Value* v, llvm::IRBuilder<>& b) {
    unsigned w = v->getType()->getIntegerBitWidth();
    if (w == 32) return v;
    if (w > 32) {
      if (auto* ext = llvm::dyn_cast<llvm::CastInst>(v);
          ext &&
          (ext->getOpcode() == llvm::Instruction::SExt ||
           ext->getOpcode() == llvm::Instruction::ZExt) &&
          ext->getSrcTy()->getIntegerBitWidth() <= 32) {
        llvm::Value* src = ext->getOperand(0);
        return ext->getOpcode() == llvm::Instruction::SExt ? b.CreateSExt(src, i32())
                                                           : b.CreateZExt(src, i32());
      }
      return b.CreateTrunc(v, i32());
    }
    return b.CreateSExt(v, i32());
  }

  PtrIndex build(llvm::Value* p, const llvm::Value* obj, llvm::Instruction* user) {
    if (auto it = index_.find(p); it != index_.end()) {
      PtrIndex r = it->second;
      for (int hops = 0; !r.residue && r.sameResidueAs && hops < 1000; ++hops) {
        const PtrIndex& next = index_.at(r.sameResidueAs);
        r.residue = next.residue;
        r.sameResidueAs = next.sameResidueAs;
      }
      return r;
    }
    const ObjectInfo& info = objects_.at(obj);
    int64_t stride = int64_t(info.stride);
    PtrIndex result;
    if (p == obj) {
      result = {llvm::ConstantInt::get(i32(), 0), 0, nullptr};
    } else if (auto* gep = llvm::dyn_cast<llvm::GEPOperator>(p)) {
      PtrIndex base = build(gep->getPointerOperand(), obj, user);
      llvm::MapVector<llvm::Value*, llvm::APInt> vars;
      llvm::APInt c(64, 0);
      if (!gep->collectOffset(dl_, 64, vars, c)) fail(user, "cannot analyse this address");
      auto* gepInst = llvm::dyn_cast<llvm::Instruction>(p);
      llvm::IRBuilder<> b(gepInst ? gepInst : user);
      if (gepInst) b.SetCurrentDebugLocation(gepInst->getDebugLoc());
      int64_t constOff = c.getSExtValue();
      llvm::Value* word = base.word;
      if (stride == 0) {
        if (!vars.empty()) fail(user, "cannot index " + describeObject(obj) + " here");
        result.word = word;
        if (base.residue) result.residue = *base.residue + constOff;
      } else {
        if (base.residue) {
          int64_t total = *base.residue + constOff;
          int64_t q = floorDiv(total, stride);
          result.residue = total - q * stride;
          if (q) word = b.CreateAdd(word, llvm::ConstantInt::get(i32(), q, true));
        } else {
          if (constOff % stride != 0)
            fail(user,
                 "cannot determine which field of " + describeObject(obj) + " this access reads");
          if (constOff)
            word = b.CreateAdd(word, llvm::ConstantInt::get(i32(), constOff / stride, true));
          result.sameResidueAs = base.sameResidueAs ? base.sameResidueAs : gep->getPointerOperand();
        }
        for (auto& [v, scale] : vars) {
          int64_t s = scale.getSExtValue();
          // A byte offset whose low bits are known zero (indvars' exit value
          // of a pointer walk: zext(((x << 2) & 252) + 4) bytes) is still a
          // whole number of elements: index by v >> t.
          unsigned t = 0;
          if (s % stride != 0) {
            const unsigned zeros = llvm::computeKnownBits(v, dl_).countMinTrailingZeros();
            while (t < zeros && t < 32 && (s * (int64_t(1) << t)) % stride != 0) ++t;
            if ((s * (int64_t(1) << t)) % stride != 0) {
              fail(user, "the address of this access into " + describeObject(obj) +
                             " is not a whole number of elements; reinterpreting memory is not "
                             "synthesizable");
            }
          }
          s *= int64_t(1) << t;
          llvm::Value* term = toI32(v, b);
          if (t) term = b.CreateAShr(term, llvm::ConstantInt::get(i32(), t), "", true);
          if (s / stride != 1)
            term = b.CreateMul(term, llvm::ConstantInt::get(i32(), s / stride, true));
          word = b.CreateAdd(word, term);
        }
        result.word = word;
      }
    } else if (auto* op = llvm::dyn_cast<llvm::Operator>(p);
               op && (op->getOpcode() == llvm::Instruction::BitCast ||
                      op->getOpcode() == llvm::Instruction::AddrSpaceCast)) {
      result = build(op->getOperand(0), obj, user);
    } else if (auto* phi = llvm::dyn_cast<llvm::PHINode>(p)) {
      llvm::IRBuilder<> b(phi);
      llvm::PHINode* np = b.CreatePHI(i32(), phi->getNumIncomingValues(), phi->getName() + ".idx");
      index_[p] = {np, std::nullopt, nullptr};
      std::optional<int64_t> residue;
      for (unsigned i = 0; i < phi->getNumIncomingValues(); ++i) {
        llvm::Value* in = phi->getIncomingValue(i);
        PtrIndex pi = (llvm::isa<llvm::UndefValue>(in))
                          ? PtrIndex{llvm::ConstantInt::get(i32(), 0), std::nullopt, nullptr}
                          : build(in, obj, user);
        np->addIncoming(pi.word, phi->getIncomingBlock(i));
        if (pi.residue) {
          if (residue && *residue != *pi.residue)
            fail(phi, "this pointer may point to different fields of " + describeObject(obj));
          residue = pi.residue;
        }
      }
      result = {np, residue, nullptr};
    } else if (auto* sel = llvm::dyn_cast<llvm::SelectInst>(p)) {
      PtrIndex t = build(sel->getTrueValue(), obj, user);
      PtrIndex f = build(sel->getFalseValue(), obj, user);
      if (!t.residue && !f.residue) result.sameResidueAs = t.sameResidueAs;
      if (t.residue && f.residue && *t.residue != *f.residue) {
        fail(sel, "this pointer may point to different fields of " + describeObject(obj));
      }
      llvm::IRBuilder<> b(sel);
      result.word = b.CreateSelect(sel->getCondition(), t.word, f.word);
      result.residue = t.residue ? t.residue : f.residue;
    } else {
      fail(user, "this pointer cannot be traced back to an array");
    }
    index_[p] = result;
    return result;
  }

  llvm::Function* accessor(bool store, llvm::Type* ty) {
    std::string name = std::string(store ? kStorePrefix : kLoadPrefix) + "i" +
                       std::to_string(ty->getIntegerBitWidth());
    llvm::Module* m = top_.getParent();
    if (llvm::Function* f = m->getFunction(name)) return f;
    llvm::FunctionType* ft = store ? llvm::FunctionType::get(llvm::Type::getVoidTy(ctx_),
                                                             {i32(), i32(), ty, i32()}, false)
                                   : llvm::FunctionType::get(ty, {i32(), i32(), i32()}, false);
    llvm::Function* f = llvm::Function::Create(ft, llvm::GlobalValue::ExternalLinkage, name, m);
    f->addFnAttr(llvm::Attribute::NoUnwind);
    return f;
  }

  void rewriteAccesses() {
    for (Access& a : accesses_) {
      PtrIndex idx = build(a.pointer, a.object, a.inst);
      bool lanes = laneObjects_.count(a.object) != 0;
      unsigned bankId = bankOf_.at({a.object, lanes ? 0 : uint64_t(*idx.residue)});
      llvm::Value* lane = llvm::ConstantInt::get(i32(), lanes ? *idx.residue : 0);
      MemoryBank& bank = map_.banks[bankId];
      // Every access must fit its bank's word: a wider one would be truncated.
      uint64_t lowBit = lanes ? uint64_t(*idx.residue) * 8 : 0;
      if (lowBit + a.type->getIntegerBitWidth() > bank.width) {
        fail(a.inst, "internal: this " + std::to_string(a.type->getIntegerBitWidth()) +
                         "-bit access into " + describeObject(a.object) + " does not fit the " +
                         std::to_string(bank.width) + "-bit words of its memory bank");
      }
      if (a.passed) {
        // The whole array goes to the callee's port: word 0 at the array's start.
        auto* ci = llvm::dyn_cast<llvm::ConstantInt>(idx.word);
        if (!ci || !ci->isZero() || (*idx.residue != 0) || fieldBases_.count(a.object))
          fail(a.inst, "the call to " +
                           sourceName(llvm::cast<llvm::CallInst>(a.inst)->getCalledFunction()) +
                           " hands over a pointer into the middle of " + describeObject(a.object) +
                           " (or a field of it); a sub-module takes whole arrays");
        // A single word (a scalar field of a split struct) has one address
        // whatever the callee's step.
        if (bank.stride != a.passed->stride && bank.depth != 1)
          fail(a.inst, "the call to " +
                           sourceName(llvm::cast<llvm::CallInst>(a.inst)->getCalledFunction()) +
                           " hands over " + describeObject(a.object) + " with words every " +
                           std::to_string(bank.stride) + " bytes, but the callee steps " +
                           std::to_string(a.passed->stride));
        // A port with fewer bits than the bank's words takes their low bits
        // (and their low byte lanes).
        const bool narrow = a.passed->width < bank.width && a.passed->storeBytes <= bank.storeBytes;
        if ((bank.width != a.passed->width && !narrow) ||
            (lanes && !narrow && bank.storeBytes != a.passed->storeBytes))
          fail(a.inst, "the call to " +
                           sourceName(llvm::cast<llvm::CallInst>(a.inst)->getCalledFunction()) +
                           " hands over " + describeObject(a.object) + " with " +
                           std::to_string(bank.width) + "-bit words, but the callee's are " +
                           std::to_string(a.passed->width) + "-bit");
        if (bank.kind == MemoryKind::Rom && a.passed->written)
          fail(a.inst, "the call to " +
                           sourceName(llvm::cast<llvm::CallInst>(a.inst)->getCalledFunction()) +
                           " writes into the constant table " + describeObject(a.object));
        bank.read = bank.read || a.passed->read;
        bank.written = bank.written || a.passed->written;
        bank.passed = true;
        auto* call = llvm::cast<llvm::CallInst>(a.inst);
        map_.calls.push_back({call, a.argNo, bankId, a.passed->residue});
        call->setArgOperand(a.argNo, llvm::ConstantPointerNull::get(
                                         llvm::cast<llvm::PointerType>(a.pointer->getType())));
        if (call->hasOperandBundles())  // navion.fields: bound now
          for (unsigned i = call->getBundleOperandsStartIndex();
               i < call->getBundleOperandsEndIndex(); ++i)
            if (call->getOperand(i) == a.pointer)
              call->setOperand(i, llvm::ConstantPointerNull::get(
                                      llvm::cast<llvm::PointerType>(a.pointer->getType())));
        continue;
      }
      llvm::IRBuilder<> b(a.inst);
      b.SetCurrentDebugLocation(a.inst->getDebugLoc());
      llvm::Value* id = llvm::ConstantInt::get(i32(), bankId);
      if (auto* ld = llvm::dyn_cast<llvm::LoadInst>(a.inst)) {
        bank.read = true;
        llvm::CallInst* call = b.CreateCall(accessor(false, a.type), {id, idx.word, lane});
        call->setMetadata(llvm::LLVMContext::MD_access_group,
                          ld->getMetadata(llvm::LLVMContext::MD_access_group));
        call->takeName(ld);
        ld->replaceAllUsesWith(call);
      } else {
        auto* st = llvm::cast<llvm::StoreInst>(a.inst);
        if (bank.kind == MemoryKind::Rom)
          fail(st, "writing into the constant table " + describeObject(a.object));
        bank.written = true;
        llvm::CallInst* call =
            b.CreateCall(accessor(true, a.type), {id, idx.word, st->getValueOperand(), lane});
        call->setMetadata(llvm::LLVMContext::MD_access_group,
                          st->getMetadata(llvm::LLVMContext::MD_access_group));
      }
      a.inst->eraseFromParent();
    }
  }

  void rewritePointerCompares() {
    std::vector<llvm::ICmpInst*> cmps;
    for (llvm::Instruction& inst : llvm::instructions(top_))
      if (auto* c = llvm::dyn_cast<llvm::ICmpInst>(&inst);
          c && c->getOperand(0)->getType()->isPointerTy())
        cmps.push_back(c);
    for (llvm::ICmpInst* c : cmps) {
      const llvm::Value* oa = objectOf(c->getOperand(0), c);
      const llvm::Value* ob = objectOf(c->getOperand(1), c);
      if (oa != ob || !objects_.count(oa))
        fail(c, "comparing pointers into different arrays is not synthesizable");
      PtrIndex a = build(c->getOperand(0), oa, c);
      PtrIndex b2 = build(c->getOperand(1), ob, c);
      if (a.residue != b2.residue)
        fail(c, "comparing pointers to different fields is not synthesizable");
      llvm::IRBuilder<> b(c);
      llvm::CmpInst::Predicate pred = c->getPredicate();
      if (llvm::CmpInst::isUnsigned(pred)) pred = llvm::CmpInst::getSignedPredicate(pred);
      llvm::Value* r = b.CreateICmp(pred, a.word, b2.word);
      c->replaceAllUsesWith(r);
      c->eraseFromParent();
    }
  }

  llvm::Function& top_;
  const llvm::DataLayout& dl_;
  llvm::LLVMContext& ctx_;
  std::vector<Access> accesses_;
  std::map<const llvm::Value*, ObjectInfo> objects_;
  std::map<const llvm::Value*, size_t> objectOrder_;
  std::map<llvm::Value*, const llvm::Value*> objectCache_;
  std::map<llvm::Value*, PtrIndex> index_;
  std::map<std::pair<const llvm::Value*, uint64_t>, unsigned> bankOf_;
  std::set<const llvm::Value*> laneObjects_;
  std::map<const llvm::Value*, FieldBase> fieldBases_;
  std::set<const llvm::Value*> structFieldBases_;  // fieldBases_ of split struct parameters
  MemoryMap map_;
  const CalleePorts& callees_;
  uint64_t maxBits_;
  std::map<const llvm::Value*, const llvm::DIVariable*> declared_;
};

const llvm::Function* calleeOf(const llvm::Value* v) {
  auto* call = llvm::dyn_cast<llvm::CallInst>(v);
  return call ? call->getCalledFunction() : nullptr;
}

}  // namespace

uint64_t MemoryMap::totalBits() const {
  uint64_t bits = 0;
  for (const MemoryBank& b : banks)
    if (b.kind != MemoryKind::Port) bits += b.depth * b.width;
  return bits;
}

MemoryMap lowerMemories(llvm::Function& top, const CalleePorts& callees, uint64_t maxBits) {
  return Lowering(top, callees, maxBits).run();
}

bool isMemoryLoad(const llvm::Value* v) {
  const llvm::Function* f = calleeOf(v);
  return f && f->getName().startswith(kLoadPrefix);
}
bool isMemoryStore(const llvm::Value* v) {
  const llvm::Function* f = calleeOf(v);
  return f && f->getName().startswith(kStorePrefix);
}
unsigned memoryBankOf(const llvm::CallInst* access) {
  return unsigned(llvm::cast<llvm::ConstantInt>(access->getArgOperand(0))->getZExtValue());
}
llvm::Value* memoryIndexOf(const llvm::CallInst* access) { return access->getArgOperand(1); }
llvm::Value* memoryStoredValue(const llvm::CallInst* store) { return store->getArgOperand(2); }
unsigned memoryLaneOf(const llvm::CallInst* access) {
  unsigned at = isMemoryStore(access) ? 3 : 2;
  return unsigned(llvm::cast<llvm::ConstantInt>(access->getArgOperand(at))->getZExtValue());
}

void markDualPorts(MemoryMap& memories, const std::vector<std::string>& names,
                   const std::string& top) {
  for (const std::string& name : names) {
    MemoryBank* hit = nullptr;
    std::string ports;
    for (MemoryBank& b : memories.banks) {
      if (b.kind != MemoryKind::Port) continue;
      ports += (ports.empty() ? "" : ", ") + b.name;
      if (b.name == name) hit = &b;
    }
    const std::string what = "rtl_gen: error: --dual-port '" + name + "': ";
    if (!hit)
      throw CompileError(what + top + " has no memory port of that name (its ports: " +
                         (ports.empty() ? std::string("none") : ports) + ")");
    if (hit->byteLanes)
      throw CompileError(
          what +
          "the port is accessed with several types (byte enables); a dual port takes whole words");
    if (!hit->read || !hit->written)
      throw CompileError(what + "the port is only " + (hit->read ? "read" : "written") +
                         "; a read port and a separate write port need both");
    hit->dualPort = true;
  }
}

}  // namespace rtlgen
