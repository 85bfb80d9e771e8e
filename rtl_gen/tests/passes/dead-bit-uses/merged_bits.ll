; %m merges the top byte of %old with the low 24 bits of %x; a chain of
; eight adds (deeper than instcombine looks) is cut to 24 bits; %t reads the
; top byte of %m (where %lo is zero); %b adds a value whose low 8 bits are
; zero and is cut to 16 bits, which the upper 8 of those 16 reach.
define i32 @f(i32 %old, i32 %x, i32 %y) {
  %hi = and i32 %old, -16777216
  %lo = and i32 %x, 16777215
  %m = or i32 %hi, %lo
  %a1 = add nuw nsw i32 %m, %y
  %a2 = add i32 %a1, %y
  %a3 = add i32 %a2, %x
  %a4 = add i32 %a3, %y
  %a5 = add i32 %a4, %x
  %a6 = add i32 %a5, %y
  %a7 = add i32 %a6, %x
  %a8 = add i32 %a7, %y
  %r = and i32 %a8, 16777215
  %t = lshr i32 %m, 24
  %k = and i32 %old, -256
  %b = add i32 %k, %x
  %bm = and i32 %b, 65535
  %s1 = add i32 %r, %t
  %s2 = xor i32 %s1, %bm
  ret i32 %s2
}
