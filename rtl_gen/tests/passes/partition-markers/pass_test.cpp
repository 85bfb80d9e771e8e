// partition-markers: the NAVION_ARRAY_PARTITION marker call becomes one
// llvm.var.annotation tagged navion.array_partition; no marker call is left.
#include "pass_test_support.h"

namespace rtlgen::passtest {
namespace {

int markerCalls(const llvm::Module& m) {
  int n = 0;
  for (const llvm::Function& f : m) n += countCalls(f, "navion_array_partition_marker");
  return n;
}

int partitionAnnotations(const llvm::Module& m) {
  int n = 0;
  for (const llvm::Function& f : m)
    for (const llvm::BasicBlock& bb : f)
      for (const llvm::Instruction& i : bb)
        if (auto* c = llvm::dyn_cast<llvm::CallBase>(&i))
          if (c->getCalledFunction() &&
              c->getCalledFunction()->getName().startswith("llvm.var.annotation"))
            if (auto* g =
                    llvm::dyn_cast<llvm::GlobalVariable>(c->getArgOperand(1)->stripPointerCasts()))
              n += g->getName().startswith("navion.array_partition");
  return n;
}

TEST(PartitionMarkersPass, MarkerCallBecomesOneAnnotation) {
  auto f = load("partition-markers", "cyclic.cpp", "cyclic");
  ASSERT_EQ(markerCalls(*f->module), 1) << "the input has one NAVION_ARRAY_PARTITION";
  ASSERT_EQ(partitionAnnotations(*f->module), 0);
  runAlone(*f, "partition-markers");
  EXPECT_EQ(markerCalls(*f->module), 0) << "marker calls left after the pass";
  EXPECT_EQ(partitionAnnotations(*f->module), 1)
      << "navion.array_partition annotations after the pass";
}

}  // namespace
}  // namespace rtlgen::passtest
