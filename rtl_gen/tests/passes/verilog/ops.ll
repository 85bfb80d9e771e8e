; Operations for expr_printer_test: one of each form the printer spells
; differently (binary operator, signed compare, extensions, truncation,
; select, helper function, byte swap).
define i32 @ops(i32 %a, i32 %b, i8 %c) {
entry:
  %sum = add i32 %a, %b
  %lt = icmp slt i32 %a, %b
  %wide = sext i8 %c to i32
  %zwide = zext i8 %c to i32
  %low = trunc i32 %a to i8
  %pick = select i1 %lt, i32 %sum, i32 7
  %lz = call i32 @llvm.ctlz.i32(i32 %pick, i1 false)
  %sw = call i32 @llvm.bswap.i32(i32 %lz)
  %shr = ashr i32 %sw, 3
  %r0 = xor i32 %shr, %wide
  %r1 = add i32 %r0, %zwide
  %lw = zext i8 %low to i32
  %r = or i32 %r1, %lw
  ret i32 %r
}

declare i32 @llvm.ctlz.i32(i32, i1)
declare i32 @llvm.bswap.i32(i32)
