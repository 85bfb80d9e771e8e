// A double that counts its arithmetic (multiplications, additions and
// subtractions, divisions, square roots, comparisons), for the operation
// figures of the BE kernels: the kernels are templates over their scalar,
// so the same source runs with double (C-sim, RTL) and with this type.
#pragma once

#include <cmath>
#include <cstdint>

namespace navion::test {

struct op_counts {
  std::int64_t mul = 0, add = 0, div = 0, sqrt = 0, cmp = 0;
  std::int64_t flops() const { return mul + add + div + sqrt; }
};

inline op_counts& counts() {
  static op_counts c;
  return c;
}

struct counted {
  double v = 0;
  counted() = default;
  counted(double x) : v(x) {}  // NOLINT: constants and inputs enter as doubles
  explicit operator double() const { return v; }
  explicit operator long long() const { return static_cast<long long>(v); }

  friend counted operator+(counted a, counted b) { return ++counts().add, counted(a.v + b.v); }
  friend counted operator-(counted a, counted b) { return ++counts().add, counted(a.v - b.v); }
  friend counted operator*(counted a, counted b) { return ++counts().mul, counted(a.v * b.v); }
  friend counted operator/(counted a, counted b) { return ++counts().div, counted(a.v / b.v); }
  friend counted operator-(counted a) { return counted(-a.v); }
  counted& operator+=(counted b) { return *this = *this + b; }
  counted& operator-=(counted b) { return *this = *this - b; }
  counted& operator*=(counted b) { return *this = *this * b; }
  friend bool operator<(counted a, counted b) { return ++counts().cmp, a.v < b.v; }
  friend bool operator>(counted a, counted b) { return ++counts().cmp, a.v > b.v; }
  friend bool operator<=(counted a, counted b) { return ++counts().cmp, a.v <= b.v; }
  friend bool operator>=(counted a, counted b) { return ++counts().cmp, a.v >= b.v; }
  friend bool operator==(counted a, counted b) { return ++counts().cmp, a.v == b.v; }
  friend bool operator!=(counted a, counted b) { return ++counts().cmp, a.v != b.v; }
  friend counted ksqrt(counted a) { return ++counts().sqrt, counted(std::sqrt(a.v)); }
};

}  // namespace navion::test
