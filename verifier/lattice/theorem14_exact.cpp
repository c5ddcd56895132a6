#include "verifier/lattice/theorem14_exact.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

#include "verifier/interval/mpfr_interval.hpp"

namespace certimesh::verifier::lattice {

namespace {
i128 iabs(i128 x) { return x < 0 ? -x : x; }
i128 gcd(i128 a, i128 b) {
  a = iabs(a);
  b = iabs(b);
  while (b) {
    const i128 t = a % b;
    a = b;
    b = t;
  }
  return a;
}
// Range guard on a reduced coefficient: every Theorem 14 quantity stays far below 2^100
// (the products themselves are checked: cmul, cadd).
void guard(i128 x) {
  const i128 lim = i128(1) << 100;
  if (x > lim || x < -lim) throw std::overflow_error("Q6: coefficient overflow");
}
int sgn(i128 x) { return x > 0 ? 1 : (x < 0 ? -1 : 0); }
}  // namespace

void throw_i128_overflow(const char* op) { throw std::overflow_error(std::string("theorem 14: __int128 overflow in ") + op); }

std::string i128_str(i128 v) {
  if (v == 0) return "0";
  const bool neg = v < 0;
  std::string s;
  while (v != 0) {
    const int d = int(v % 10);
    s.insert(s.begin(), char('0' + (d < 0 ? -d : d)));
    v /= 10;
  }
  return neg ? "-" + s : s;
}

Q6 Q6::make(i128 a, i128 b, i128 d) {
  if (d == 0) throw std::domain_error("Q6: zero denominator");
  if (d < 0) {
    a = -a;
    b = -b;
    d = -d;
  }
  i128 g = gcd(gcd(a, b), d);
  if (g > 1) {
    a /= g;
    b /= g;
    d /= g;
  }
  guard(a);
  guard(b);
  guard(d);
  return {a, b, d};
}
Q6 Q6::rational(i128 n, i128 den) { return make(n, 0, den); }
Q6 operator+(const Q6& x, const Q6& y) {
  return Q6::make(cadd(cmul(x.a, y.d), cmul(y.a, x.d)), cadd(cmul(x.b, y.d), cmul(y.b, x.d)), cmul(x.d, y.d));
}
Q6 operator-(const Q6& x) { return {-x.a, -x.b, x.d}; }
Q6 operator-(const Q6& x, const Q6& y) { return x + (-y); }
Q6 operator*(const Q6& x, const Q6& y) {
  return Q6::make(cadd(cmul(x.a, y.a), cmul(6, x.b, y.b)), cadd(cmul(x.a, y.b), cmul(x.b, y.a)), cmul(x.d, y.d));
}

int Q6::sign() const {
  const int sa = sgn(a), sb = sgn(b);
  if (sb == 0) return sa;
  if (sa == 0) return sb;
  if (sa == sb) return sa;
  // a and b√6 of opposite signs: compare a² with 6b².
  const i128 a2 = cmul(a, a), b2 = cmul(6, b, b);
  guard(a2);
  guard(b2);
  if (a2 == b2) return 0;  // impossible for b != 0 (√6 irrational), kept for completeness
  return a2 > b2 ? sa : sb;
}

long double Q6::approx() const { return ((long double)a + (long double)b * std::sqrt(6.0L)) / (long double)d; }

void Q6::enclose(double& lo, double& hi) const {
  MpfrInterval::PrecisionScope ps(128);
  const auto to_m = [](i128 v) {
    if (v > i128(INT64_MAX) || v < i128(INT64_MIN)) throw std::overflow_error("Q6::enclose: too large");
    return MpfrInterval((long long)v);
  };
  const MpfrInterval v = (to_m(a) + to_m(b) * sqrt(MpfrInterval(6))) / to_m(d);
  lo = v.lower();
  hi = v.upper();
}

std::string Q6::str() const {
  std::ostringstream o;
  const bool frac = d != 1;
  if (b == 0) return frac ? i128_str(a) + "/" + i128_str(d) : i128_str(a);
  std::string num;
  const std::string bs = (b == 1 ? "" : b == -1 ? "-" : i128_str(b)) + "√6";
  if (a == 0)
    num = bs;
  else
    num = i128_str(a) + (b > 0 ? "+" : "") + bs;
  return frac ? "(" + num + ")/" + i128_str(d) : num;
}

Q6 eval(const SepQuad& q, const std::array<Q6, 3>& p) {
  Q6 s = Q6::rational(q.C);
  for (int i = 0; i < 3; ++i) s = s + Q6::rational(q.M) * p[i] * p[i] + Q6::rational(q.N[i]) * p[i];
  return s;
}

double eval_double(const SepQuad& q, const std::array<double, 3>& p) {
  double s = double(q.C);
  for (int i = 0; i < 3; ++i) s += double(q.M) * p[i] * p[i] + double(q.N[i]) * p[i];
  return s;
}

namespace {
struct AxisMin {
  Q6 value, arg;
  bool attainable = true;  // some minimiser is a point of the (half-open) range
};
// min over [lo, hi] of g(t) = M t² + N t.
AxisMin axis_min(i128 M, i128 N, const AxisRange& r) {
  const auto g = [&](const Q6& t) { return Q6::rational(M) * t * t + Q6::rational(N) * t; };
  struct Cand {
    Q6 t, v;
    bool in_box;
  };
  Cand c[3] = {{r.lo, g(r.lo), !r.lo_open}, {r.hi, g(r.hi), !r.hi_open}, {}};
  int n = 2;
  if (M == 0 && N == 0) return {Q6{}, r.hi, true};  // constant
  if (M > 0) {
    const Q6 v = Q6::rational(-N, 2 * M);
    if (cmp(v, r.lo) > 0 && cmp(v, r.hi) < 0) c[n++] = {v, g(v), true};
  }
  AxisMin best{c[0].v, c[0].t, c[0].in_box};
  for (int i = 1; i < n; ++i) {
    const int k = cmp(c[i].v, best.value);
    if (k < 0)
      best = {c[i].v, c[i].t, c[i].in_box};
    else if (k == 0 && c[i].in_box && !best.attainable)
      best = {c[i].v, c[i].t, true};
  }
  return best;
}
}  // namespace

Positivity strictly_positive(const SepQuad& q, const Box3& box) {
  Positivity r;
  Q6 total = Q6::rational(q.C);
  bool all_attainable = true;
  for (int i = 0; i < 3; ++i) {
    const AxisMin m = axis_min(q.M, q.N[i], box[i]);
    total = total + m.value;
    r.argmin[i] = m.arg;
    all_attainable = all_attainable && m.attainable;
  }
  r.infimum = total;
  r.argmin_in_box = all_attainable;
  const int s = total.sign();
  r.strictly_positive = s > 0 || (s == 0 && !all_attainable);
  return r;
}

bool violating_point(const SepQuad& q, const Box3& box, bool allow_zero, std::array<Q6, 3>& p) {
  const Positivity pos = strictly_positive(q, box);
  if (pos.strictly_positive) return false;
  p = pos.argmin;
  const auto ok = [&](const std::array<Q6, 3>& x) {
    const int s = eval(q, x).sign();
    return s < 0 || (allow_zero && s == 0);
  };
  const auto inside = [&](const std::array<Q6, 3>& x) {
    for (int i = 0; i < 3; ++i) {
      const int l = cmp(x[i], box[i].lo), h = cmp(x[i], box[i].hi);
      if (l < 0 || h > 0 || (l == 0 && box[i].lo_open) || (h == 0 && box[i].hi_open)) return false;
    }
    return true;
  };
  if (inside(p) && ok(p)) return true;
  for (int k = 8; k <= 40; k += 4) {  // step 2^-k inwards on the open faces
    std::array<Q6, 3> x = p;
    const Q6 eps = Q6::rational(1, i128(1) << k);
    for (int i = 0; i < 3; ++i) {
      if (box[i].lo_open && cmp(x[i], box[i].lo) == 0) x[i] = x[i] + eps;
      if (box[i].hi_open && cmp(x[i], box[i].hi) == 0) x[i] = x[i] - eps;
    }
    if (inside(x) && ok(x)) {
      p = x;
      return true;
    }
  }
  return false;
}

}  // namespace certimesh::verifier::lattice
