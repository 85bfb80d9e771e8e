; Three blocks: an add and a signed max of i13, a branch to a block that
; widens to i130 and shifts, and a phi joining the two paths.
define i13 @f(i13 %a, i13 %b, i1 %c) {
entry:
  %s = add i13 %a, %b
  %m = call i13 @llvm.smax.i13(i13 %s, i13 7)
  br i1 %c, label %then, label %done
then:
  %w = zext i13 %m to i130
  %x = shl i130 %w, 100
  %t = trunc i130 %x to i13
  br label %done
done:
  %r = phi i13 [ %m, %entry ], [ %t, %then ]
  ret i13 %r
}
declare i13 @llvm.smax.i13(i13, i13)
