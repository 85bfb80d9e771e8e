// A 32 Gbit local array.
int k(int i, int v) {
  int buf[1000000000];
  buf[i] = v;
  return buf[i ^ 1];
}
