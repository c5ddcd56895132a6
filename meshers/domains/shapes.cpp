#include "meshers/domains/shapes.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <cstring>
#include <sstream>

#include "geometry/errors.hpp"

namespace certimesh {
namespace {

constexpr double kTwoPi = 6.28318530717958647692;

double norm(const Vec3d& p) { return std::sqrt(dot(p, p)); }

// The box's coordinate ranges as enclosures.
std::array<Enclosure, 3> ranges(const Box3& b) {
  return {Enclosure{b.lo.x, b.hi.x}, Enclosure{b.lo.y, b.hi.y}, Enclosure{b.lo.z, b.hi.z}};
}
std::string num(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

class Sphere final : public CutFunction {
 public:
  explicit Sphere(double r) : r_(r) {}
  double value(const Vec3d& p) const override { return r_ - norm(p); }
  Box3 bounds() const override { return {{-r_, -r_, -r_}, {r_, r_, r_}}; }
  std::vector<Vec3d> seeds() const override { return {{0, 0, 0}}; }
  double lipschitz() const override { return 1.0; }  // a distance-like function
  std::optional<Enclosure> range(const Box3& b) const override {
    const auto r = ranges(b);
    return Enclosure::point(r_) - sqrt(square(r[0]) + square(r[1]) + square(r[2]));
  }
  std::string describe() const override { return "sphere(r=" + num(r_) + ")"; }

 private:
  double r_;
};

class Torus final : public CutFunction {
 public:
  Torus(double R, double r) : R_(R), r_(r) {}
  double value(const Vec3d& p) const override {
    const double q = std::sqrt(p.x * p.x + p.y * p.y) - R_;
    return r_ - std::sqrt(q * q + p.z * p.z);
  }
  Box3 bounds() const override { return {{-R_ - r_, -R_ - r_, -r_}, {R_ + r_, R_ + r_, r_}}; }
  std::vector<Vec3d> seeds() const override { return {{R_, 0, 0}}; }
  double lipschitz() const override { return 1.0; }  // a distance-like function
  std::optional<Enclosure> range(const Box3& b) const override {
    const auto r = ranges(b);
    const Enclosure q = sqrt(square(r[0]) + square(r[1])) - Enclosure::point(R_);
    return Enclosure::point(r_) - sqrt(square(q) + square(r[2]));
  }
  std::string describe() const override { return "torus(R=" + num(R_) + ", r=" + num(r_) + ")"; }

 private:
  double R_, r_;
};

class BoxShape final : public CutFunction {
 public:
  explicit BoxShape(Vec3d h) : h_(h) {}
  double value(const Vec3d& p) const override {
    return -std::max({std::fabs(p.x) - h_.x, std::fabs(p.y) - h_.y, std::fabs(p.z) - h_.z});
  }
  Box3 bounds() const override { return {-h_, h_}; }
  std::vector<Vec3d> seeds() const override { return {{0, 0, 0}}; }
  double lipschitz() const override { return 1.0; }  // a distance-like function
  std::optional<Enclosure> range(const Box3& b) const override {
    const auto r = ranges(b);
    Enclosure m = abs(r[0]) - Enclosure::point(h_.x);
    m = max(m, abs(r[1]) - Enclosure::point(h_.y));
    m = max(m, abs(r[2]) - Enclosure::point(h_.z));
    return -m;
  }
  std::string describe() const override { return "box(" + num(h_.x) + ", " + num(h_.y) + ", " + num(h_.z) + ")"; }

 private:
  Vec3d h_;
};

// The gyroid labyrinth {g > 0} within a ball. Clipping cuts the labyrinth into pieces that
// only connect outside the ball, so no finite seed list is promised: the mesher scans.
class Gyroid final : public CutFunction {
 public:
  Gyroid(double period, double radius) : k_(kTwoPi / period), period_(period), radius_(radius) {}
  double value(const Vec3d& p) const override {
    const double x = k_ * p.x, y = k_ * p.y, z = k_ * p.z;
    const double g = std::sin(x) * std::cos(y) + std::sin(y) * std::cos(z) + std::sin(z) * std::cos(x);
    // Scale g (|∇g| ≤ k·√(3·...)) to roughly unit slope so the min() mixes like distances.
    return std::min(g / k_, radius_ - norm(p));
  }
  Box3 bounds() const override { return {{-radius_, -radius_, -radius_}, {radius_, radius_, radius_}}; }
  // |∇(g/k)| ≤ 2√3 (each partial of g is a sum of two terms bounded by k); the ball has 1.
  double lipschitz() const override { return 2.0 * std::sqrt(3.0); }
  std::string describe() const override { return "gyroid(period=" + num(period_) + ", radius=" + num(radius_) + ")"; }

 private:
  double k_, period_, radius_;
};

// Isosurface triangulation torture (Fig. 3.13). The value is a function of the exact bits
// of p, so re-probing a point gives the same answer; beyond `radius` it is negative.
class Torture final : public CutFunction {
 public:
  Torture(uint64_t seed, double radius) : seed_(seed), radius_(radius) {}
  double value(const Vec3d& p) const override {
    const double chance = std::max(0.0, 1.0 - norm(p) / radius_);
    uint64_t h = seed_;
    for (double c : {p.x, p.y, p.z}) {
      uint64_t bits;
      std::memcpy(&bits, &c, sizeof bits);
      h = mix(h ^ bits);
    }
    const double u = double((h >> 11) + 1) * 0x1.0p-53;  // (0, 1]
    return chance - u;
  }
  Box3 bounds() const override { return {{-radius_, -radius_, -radius_}, {radius_, radius_, radius_}}; }
  std::string describe() const override { return "torture(seed=" + std::to_string(seed_) + ", radius=" + num(radius_) + ")"; }

 private:
  static uint64_t mix(uint64_t z) {  // splitmix64 finaliser
    z += 0x9e3779b97f4a7c15ull;
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ull;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebull;
    return z ^ (z >> 31);
  }
  uint64_t seed_;
  double radius_;
};

enum class CsgOp { Union, Intersection, Difference };

class Csg final : public CutFunction {
 public:
  Csg(CsgOp op, std::vector<CutFunctionPtr> parts) : op_(op), parts_(std::move(parts)) {}
  double value(const Vec3d& p) const override {
    double v = parts_[0]->value(p);
    for (size_t i = 1; i < parts_.size(); ++i) {
      const double w = parts_[i]->value(p);
      v = op_ == CsgOp::Union ? std::max(v, w) : op_ == CsgOp::Intersection ? std::min(v, w) : std::min(v, -w);
    }
    return v;
  }
  Box3 bounds() const override {
    Box3 b = parts_[0]->bounds();
    for (size_t i = 1; i < parts_.size() && op_ != CsgOp::Difference; ++i) {
      const Box3 c = parts_[i]->bounds();
      for (int a = 0; a < 3; ++a) {
        b.lo[a] = op_ == CsgOp::Union ? std::min(b.lo[a], c.lo[a]) : std::max(b.lo[a], c.lo[a]);
        b.hi[a] = op_ == CsgOp::Union ? std::max(b.hi[a], c.hi[a]) : std::min(b.hi[a], c.hi[a]);
      }
    }
    return b;
  }
  std::vector<Vec3d> seeds() const override {
    std::vector<Vec3d> out;
    if (op_ == CsgOp::Union) {
      for (const auto& p : parts_) {
        const auto s = p->seeds();
        if (s.empty()) return {};  // a part without seeds: the union cannot promise either
        out.insert(out.end(), s.begin(), s.end());
      }
      return out;
    }
    // Intersection and difference can split components: no promise, scan.
    return {};
  }
  double lipschitz() const override {  // max, min and negation keep the largest constant
    double l = 0;
    for (const auto& p : parts_) l = std::max(l, p->lipschitz());
    return l;
  }
  std::optional<Enclosure> range(const Box3& b) const override {
    auto v = parts_[0]->range(b);
    for (size_t i = 1; i < parts_.size() && v; ++i) {
      const auto w = parts_[i]->range(b);
      if (!w) return std::nullopt;
      v = op_ == CsgOp::Union ? max(*v, *w) : op_ == CsgOp::Intersection ? min(*v, *w) : min(*v, -*w);
    }
    return v;
  }
  std::string describe() const override {
    std::string s = op_ == CsgOp::Union ? "union(" : op_ == CsgOp::Intersection ? "intersection(" : "difference(";
    for (size_t i = 0; i < parts_.size(); ++i) s += (i ? ", " : "") + parts_[i]->describe();
    return s + ")";
  }

 private:
  CsgOp op_;
  std::vector<CutFunctionPtr> parts_;
};

class Affine final : public CutFunction {
 public:
  Affine(CutFunctionPtr inner, Vec3d shift, double scale) : inner_(std::move(inner)), shift_(shift), scale_(scale) {}
  double value(const Vec3d& p) const override { return scale_ * inner_->value((1.0 / scale_) * (p - shift_)); }
  Box3 bounds() const override {
    const Box3 b = inner_->bounds();
    return {scale_ * b.lo + shift_, scale_ * b.hi + shift_};
  }
  std::vector<Vec3d> seeds() const override {
    auto s = inner_->seeds();
    for (auto& p : s) p = scale_ * p + shift_;
    return s;
  }
  double lipschitz() const override { return inner_->lipschitz(); }  // s·f(p/s): same slope
  std::optional<Enclosure> range(const Box3& b) const override {
    // The preimage box (p − shift)/scale, enclosed outward, then scale·f.
    Box3 pre;
    const auto r = ranges(b);
    for (int a = 0; a < 3; ++a) {
      const Enclosure d = r[a] - Enclosure::point(shift_[a]);
      // Division by scale > 0: divide both ends and widen.
      const Enclosure q = Enclosure::widen(d.lo / scale_, d.hi / scale_);
      pre.lo[a] = q.lo;
      pre.hi[a] = q.hi;
    }
    const auto v = inner_->range(pre);
    if (!v) return std::nullopt;
    return Enclosure::point(scale_) * *v;
  }
  std::string describe() const override {
    return "affine(" + num(scale_) + ", " + num(shift_.x) + ", " + num(shift_.y) + ", " + num(shift_.z) + ", " + inner_->describe() + ")";
  }

 private:
  CutFunctionPtr inner_;
  Vec3d shift_;
  double scale_;
};

// Recursive-descent parser: expr := name [ '(' arg {',' arg} ')' ], arg := number | expr.
class Parser {
 public:
  explicit Parser(const std::string& s) : s_(s) {}
  CutFunctionPtr parse() {
    auto f = expr();
    skip();
    if (pos_ != s_.size()) fail("unexpected '" + std::string(1, s_[pos_]) + "'");
    return f;
  }

 private:
  struct Arg {
    bool is_number = false;
    double number = 0;
    CutFunctionPtr shape;
  };

  [[noreturn]] void fail(const std::string& what) const {
    throw InputError("shape '" + s_ + "' at character " + std::to_string(pos_ + 1) + ": " + what + " (known: " + shape_help() + ")");
  }
  void skip() {
    while (pos_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[pos_]))) ++pos_;
  }
  Arg arg() {
    skip();
    if (pos_ < s_.size() && (std::isdigit(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '-' || s_[pos_] == '+' || s_[pos_] == '.')) {
      const char* begin = s_.c_str() + pos_;
      char* end = nullptr;
      const double v = std::strtod(begin, &end);
      if (end == begin || !std::isfinite(v)) fail("bad number");
      pos_ += size_t(end - begin);
      return {true, v, nullptr};
    }
    return {false, 0, expr()};
  }
  CutFunctionPtr expr() {
    skip();
    const size_t start = pos_;
    while (pos_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[pos_])) || s_[pos_] == '_')) ++pos_;
    const std::string name = s_.substr(start, pos_ - start);
    if (name.empty()) fail("expected a shape name");
    std::vector<Arg> args;
    skip();
    if (pos_ < s_.size() && s_[pos_] == '(') {
      ++pos_;
      skip();
      if (pos_ < s_.size() && s_[pos_] == ')') {
        ++pos_;
      } else {
        for (;;) {
          args.push_back(arg());
          skip();
          if (pos_ < s_.size() && s_[pos_] == ',') { ++pos_; continue; }
          if (pos_ < s_.size() && s_[pos_] == ')') { ++pos_; break; }
          fail("expected ',' or ')'");
        }
      }
    }
    return build(name, args);
  }
  std::vector<double> numbers(const std::string& name, const std::vector<Arg>& a, size_t max) {
    std::vector<double> v;
    for (const auto& x : a) {
      if (!x.is_number) fail(name + " takes numbers");
      v.push_back(x.number);
    }
    if (v.size() > max) fail(name + " takes at most " + std::to_string(max) + " numbers");
    return v;
  }
  double positive(const std::string& name, double v) {
    if (!(v > 0) || !std::isfinite(v)) fail(name + " needs positive sizes");
    return v;
  }
  CutFunctionPtr build(const std::string& name, const std::vector<Arg>& a) {
    if (name == "sphere") {
      const auto v = numbers(name, a, 1);
      return std::make_shared<Sphere>(positive(name, v.empty() ? 1.0 : v[0]));
    }
    if (name == "torus") {
      const auto v = numbers(name, a, 2);
      const double R = v.size() > 0 ? v[0] : 1.0, r = v.size() > 1 ? v[1] : 0.4;
      positive(name, R);
      positive(name, r);
      if (r >= R) fail("torus needs r < R");
      return std::make_shared<Torus>(R, r);
    }
    if (name == "box") {
      const auto v = numbers(name, a, 3);
      const double hx = v.size() > 0 ? v[0] : 1.0;
      return std::make_shared<BoxShape>(Vec3d{positive(name, hx), positive(name, v.size() > 1 ? v[1] : hx), positive(name, v.size() > 2 ? v[2] : hx)});
    }
    if (name == "gyroid") {
      const auto v = numbers(name, a, 2);
      return std::make_shared<Gyroid>(positive(name, v.size() > 0 ? v[0] : 1.0), positive(name, v.size() > 1 ? v[1] : 1.0));
    }
    if (name == "torture") {
      const auto v = numbers(name, a, 2);
      const double seed = v.size() > 0 ? v[0] : 1.0;
      if (seed < 0 || seed != std::floor(seed)) fail("torture seed must be a whole number ≥ 0");
      return std::make_shared<Torture>(uint64_t(seed), positive(name, v.size() > 1 ? v[1] : 1.0));
    }
    if (name == "union" || name == "intersection" || name == "difference") {
      std::vector<CutFunctionPtr> parts;
      for (const auto& x : a) {
        if (x.is_number) fail(name + " takes shapes");
        parts.push_back(x.shape);
      }
      if (parts.size() < 2 || (name == "difference" && parts.size() != 2)) fail(name + " needs " + (name == "difference" ? "two shapes" : "at least two shapes"));
      const CsgOp op = name == "union" ? CsgOp::Union : name == "intersection" ? CsgOp::Intersection : CsgOp::Difference;
      return std::make_shared<Csg>(op, std::move(parts));
    }
    if (name == "translate") {
      if (a.size() != 4 || !a[0].is_number || !a[1].is_number || !a[2].is_number || a[3].is_number) fail("translate(x, y, z, shape)");
      return std::make_shared<Affine>(a[3].shape, Vec3d{a[0].number, a[1].number, a[2].number}, 1.0);
    }
    if (name == "scale") {
      if (a.size() != 2 || !a[0].is_number || a[1].is_number) fail("scale(s, shape)");
      return std::make_shared<Affine>(a[1].shape, Vec3d{0, 0, 0}, positive(name, a[0].number));
    }
    fail("unknown shape '" + name + "'");
  }

  const std::string& s_;
  size_t pos_ = 0;
};

}  // namespace

CutFunctionPtr make_shape(const std::string& expression) { return Parser(expression).parse(); }

std::string shape_help() {
  return "sphere(r), torus(R,r), box(hx,hy,hz), gyroid(period,radius), torture(seed,radius), "
         "union(A,B,...), intersection(A,B,...), difference(A,B), translate(x,y,z,A), scale(s,A)";
}

}  // namespace certimesh
