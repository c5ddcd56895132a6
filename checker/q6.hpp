// Exact numbers of Q(√6): (a + b√6)/d with GMP integers (d > 0), for the checker's exact
// decisions of Theorem 14 (corner values and polynomial sign certificates).
#pragma once
#include <gmpxx.h>

#include <vector>

namespace certimesh::check {

struct Q6 {
  mpz_class a = 0, b = 0, d = 1;
  static Q6 rational(long n, long den = 1) {
    Q6 q;
    q.a = n;
    q.d = den;
    q.normalize();
    return q;
  }
  static Q6 of(long a, long b, long d) {
    Q6 q;
    q.a = a, q.b = b, q.d = d;
    q.normalize();
    return q;
  }
  void normalize();
  int sign() const;
};
Q6 operator+(const Q6& x, const Q6& y);
Q6 operator-(const Q6& x, const Q6& y);
Q6 operator*(const Q6& x, const Q6& y);
Q6 operator-(const Q6& x);

// Polynomials in t over Q(√6), coefficients by increasing degree.
using Poly6 = std::vector<Q6>;
Poly6 operator+(const Poly6& x, const Poly6& y);
Poly6 operator-(const Poly6& x, const Poly6& y);
Poly6 operator*(const Poly6& x, const Poly6& y);

}  // namespace certimesh::check
