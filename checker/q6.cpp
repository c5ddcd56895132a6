#include "checker/q6.hpp"

#include <algorithm>

namespace certimesh::check {

void Q6::normalize() {
  if (sgn(d) < 0) a = -a, b = -b, d = -d;
  mpz_class g = gcd(gcd(a, b), d);
  if (g > 1) a /= g, b /= g, d /= g;
}

int Q6::sign() const {
  const int sa = sgn(a), sb = sgn(b);
  if (sb == 0) return sa;
  if (sa == 0 || sa == sb) return sb;
  // a and b√6 of opposite signs: compare a² with 6b² (never equal: √6 is irrational).
  const mpz_class a2 = a * a, b2 = 6 * b * b;
  return a2 > b2 ? sa : sb;
}

Q6 operator+(const Q6& x, const Q6& y) {
  Q6 r;
  r.a = x.a * y.d + y.a * x.d;
  r.b = x.b * y.d + y.b * x.d;
  r.d = x.d * y.d;
  r.normalize();
  return r;
}
Q6 operator-(const Q6& x) {
  Q6 r = x;
  r.a = -r.a, r.b = -r.b;
  return r;
}
Q6 operator-(const Q6& x, const Q6& y) { return x + (-y); }
Q6 operator*(const Q6& x, const Q6& y) {
  Q6 r;
  r.a = x.a * y.a + 6 * x.b * y.b;
  r.b = x.a * y.b + x.b * y.a;
  r.d = x.d * y.d;
  r.normalize();
  return r;
}

Poly6 operator+(const Poly6& x, const Poly6& y) {
  Poly6 r(std::max(x.size(), y.size()));
  for (size_t i = 0; i < r.size(); ++i) r[i] = (i < x.size() ? x[i] : Q6{}) + (i < y.size() ? y[i] : Q6{});
  return r;
}
Poly6 operator-(const Poly6& x, const Poly6& y) {
  Poly6 r(std::max(x.size(), y.size()));
  for (size_t i = 0; i < r.size(); ++i) r[i] = (i < x.size() ? x[i] : Q6{}) - (i < y.size() ? y[i] : Q6{});
  return r;
}
Poly6 operator*(const Poly6& x, const Poly6& y) {
  if (x.empty() || y.empty()) return {};
  Poly6 r(x.size() + y.size() - 1);
  for (size_t i = 0; i < x.size(); ++i)
    for (size_t j = 0; j < y.size(); ++j) r[i + j] = r[i + j] + x[i] * y[j];
  return r;
}

}  // namespace certimesh::check
