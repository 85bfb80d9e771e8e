// 16 x 32 = 512 bits of RAM: above a --max-memory-bits of 256.
int big(int i, int v) {
  int buf[16];
  buf[i & 15] = v;
  return buf[(i + 1) & 15];
}
