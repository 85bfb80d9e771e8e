// A static local initialized at run time (a guard variable natively).
int f(int a) { return a + 1; }
int k(int a) {
  static int s = f(a);
  return s + a;
}
