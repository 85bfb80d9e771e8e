#include "risc.h"

#include <cstdlib>

// The step bound comes from the build (navion_add_hls_kernel CLANG_ARGS), so
// that the native and the RTL builds both need it.
#ifndef RISC_MAX_STEPS
#error "build with -DRISC_MAX_STEPS=<n> (CLANG_ARGS)"
#endif

namespace {

// Instruction: op[15:12] rd[11:9] rs[8:6] rt/imm[5:0] (imm signed). The
// branches compare rd with rs and jump by imm; jmp jumps by imm.
enum Op : uint16_t { kAddi, kAdd, kSub, kMul, kXor, kAnd, kLw, kSw, kBeq, kBne, kBge, kJmp, kHalt };

constexpr uint16_t enc(Op op, int rd, int rs, int rt) {
  return uint16_t(op << 12 | (rd & 7) << 9 | (rs & 7) << 6 | (rt & 63));
}

// r2 = n, r3 = seed (set by the caller); r1 = sum, r4 = i.
const uint16_t kProgram[] = {
    enc(kAddi, 1, 0, 0),  // 0: r1 = 0
    enc(kAddi, 4, 0, 0),  // 1: r4 = 0
    enc(kBge, 4, 2, 10),  // 2: if (i >= n) goto 12
    enc(kMul, 5, 4, 4),   // 3: r5 = i * i
    enc(kXor, 6, 4, 3),   // 4: r6 = i ^ seed
    enc(kAdd, 5, 5, 6),   // 5: r5 += r6
    enc(kAnd, 6, 4, 7),   // 6: r6 = i & r7 (r7 = 63)
    enc(kSw, 5, 6, 0),    // 7: mem[r6] = r5
    enc(kLw, 6, 6, 0),    // 8: r6 = mem[r6]
    enc(kAdd, 1, 1, 6),   // 9: r1 += r6
    enc(kAddi, 4, 4, 1),  // 10: ++i
    enc(kJmp, 0, 0, -9),  // 11: goto 2
    enc(kHalt, 0, 0, 0),  // 12
};
constexpr int kProgramSize = int(sizeof(kProgram) / sizeof(kProgram[0]));

int32_t sext6(int32_t v) { return (v & 32) ? v - 64 : v; }

}  // namespace

int32_t risc(int32_t n, int32_t seed, int32_t* steps) {
  int32_t r[8] = {0, 0, n, seed, 0, 0, 0, 63};
  int32_t mem[64] = {0};
  int32_t pc = 0, count = 0;
  for (; count < RISC_MAX_STEPS && pc >= 0 && pc < kProgramSize; ++count) {
    const uint16_t in = kProgram[pc];
    const int op = in >> 12, rd = (in >> 9) & 7, rs = (in >> 6) & 7, rt = in & 63;
    int32_t next = pc + 1;
    switch (op) {
      case kAddi:
        r[rd] = r[rs] + sext6(rt);
        break;
      case kAdd:
        r[rd] = r[rs] + r[rt & 7];
        break;
      case kSub:
        r[rd] = r[rs] - r[rt & 7];
        break;
      case kMul:
        r[rd] = r[rs] * r[rt & 7];
        break;
      case kXor:
        r[rd] = r[rs] ^ r[rt & 7];
        break;
      case kAnd:
        r[rd] = r[rs] & r[rt & 7];
        break;
      case kLw:
        r[rd] = mem[(r[rs] + sext6(rt)) & 63];
        break;
      case kSw:
        mem[(r[rs] + sext6(rt)) & 63] = r[rd];
        break;
      case kBge:
        if (r[rd] >= r[rs]) next = pc + sext6(rt);
        break;
      case kJmp:
        next = pc + sext6(rt);
        break;
      case kBeq:
        if (r[rd] == r[rs]) next = pc + sext6(rt);
        break;
      case kBne:
        if (r[rd] != r[rs]) next = pc + sext6(rt);
        break;
      default:
        next = -1;
        break;
    }
    r[0] = 0;
    pc = next;
  }
  *steps = count;
  // Out of steps with the program still running: the end of the interpreter
  // with status 2, as a simulator ends on a hung program.
  if (pc >= 0 && pc < kProgramSize && kProgram[pc] >> 12 != kHalt) std::exit(2);
  return r[1];
}
