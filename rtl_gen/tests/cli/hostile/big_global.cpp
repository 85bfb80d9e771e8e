// 32 Gbit of RAM: rejected at the declaration before any contents are built.
static int buf[1000000000];
int k(int i, int v) {
  buf[i] = v;
  return buf[i ^ 1];
}
