// A template top with one instance: --top k names k<3>.
template <int N>
int k(int a) {
  return a * N;
}
int use(int a) { return k<3>(a); }
