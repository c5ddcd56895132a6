#include "meshers/stuffing/size_field.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cstdint>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>
#include <unordered_map>
#include <vector>

#include "geometry/errors.hpp"
#include "geometry/parse_number.hpp"

namespace certimesh::stuffing {
namespace {

std::vector<std::string> split(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  std::istringstream in(s);
  while (std::getline(in, cur, sep)) out.push_back(cur);
  return out;
}

double number(const std::string& s, const std::string& expr) {
  const std::optional<double> v = parse_double(s);
  if (!v || !std::isfinite(*v)) throw InputError("--size-field " + expr + ": '" + s + "' is not a number");
  return *v;
}

std::vector<double> numbers(const std::string& s, size_t n, const std::string& expr) {
  const auto parts = split(s, ',');
  if (parts.size() != n) throw InputError("--size-field " + expr + ": expected " + std::to_string(n) + " comma-separated numbers, got '" + s + "'");
  std::vector<double> v;
  for (const auto& p : parts) v.push_back(number(p, expr));
  return v;
}

// h = H0 + G·d(x), d a distance.
class DistanceField : public SizeField {
 public:
  enum class Kind { Point, Plane, Shell };
  DistanceField(Kind k, std::vector<double> g, double h0, double grade, std::string text)
      : k_(k), g_(std::move(g)), h0_(h0), grade_(grade), text_(std::move(text)) {}
  double at(const Vec3d& x) const override {
    double d = 0;
    switch (k_) {
      case Kind::Point:
      case Kind::Shell: {
        const double dx = x.x - g_[0], dy = x.y - g_[1], dz = x.z - g_[2];
        d = std::sqrt(dx * dx + dy * dy + dz * dz);
        if (k_ == Kind::Shell) d = std::abs(d - g_[3]);
        break;
      }
      case Kind::Plane: {
        const double n = std::sqrt(g_[0] * g_[0] + g_[1] * g_[1] + g_[2] * g_[2]);
        d = std::abs(g_[0] * x.x + g_[1] * x.y + g_[2] * x.z - g_[3]) / n;
        break;
      }
    }
    return h0_ + grade_ * d;
  }
  std::string describe() const override { return text_; }

 private:
  Kind k_;
  std::vector<double> g_;
  double h0_, grade_;
  std::string text_;
};

class ConstantField : public SizeField {
 public:
  ConstantField(double h, std::string text) : h_(h), text_(std::move(text)) {}
  double at(const Vec3d&) const override { return h_; }
  std::string describe() const override { return text_; }

 private:
  double h_;
  std::string text_;
};

class CurvatureField : public SizeField {
 public:
  CurvatureField(const CutFunction& f, double c, double lo, double hi, double step) : f_(f), c_(c), lo_(lo), hi_(hi), e_(step) {}
  double at(const Vec3d& x) const override {
    // div(∇f/|∇f|) by central differences of the normalised gradient.
    const auto unit_grad = [this](const Vec3d& p, bool& ok) {
      const double gx = f_.value({p.x + e_, p.y, p.z}) - f_.value({p.x - e_, p.y, p.z});
      const double gy = f_.value({p.x, p.y + e_, p.z}) - f_.value({p.x, p.y - e_, p.z});
      const double gz = f_.value({p.x, p.y, p.z + e_}) - f_.value({p.x, p.y, p.z - e_});
      const double n = std::sqrt(gx * gx + gy * gy + gz * gz);
      ok = ok && n > 0 && std::isfinite(n);
      return n > 0 ? Vec3d{gx / n, gy / n, gz / n} : Vec3d{0, 0, 0};
    };
    bool ok = true;
    const double div = (unit_grad({x.x + e_, x.y, x.z}, ok).x - unit_grad({x.x - e_, x.y, x.z}, ok).x +
                        unit_grad({x.x, x.y + e_, x.z}, ok).y - unit_grad({x.x, x.y - e_, x.z}, ok).y +
                        unit_grad({x.x, x.y, x.z + e_}, ok).z - unit_grad({x.x, x.y, x.z - e_}, ok).z) /
                       (2 * e_);
    if (!ok || !std::isfinite(div) || div == 0) return hi_;
    return std::clamp(c_ / std::abs(div), lo_, hi_);
  }
  std::string describe() const override {
    char buf[128];
    std::snprintf(buf, sizeof buf, "curvature %g/|kappa| in [%g, %g]", c_, lo_, hi_);
    return buf;
  }

 private:
  const CutFunction& f_;
  double c_, lo_, hi_, e_;
};

class MemoField : public SizeField {
 public:
  explicit MemoField(const SizeField& h) : h_(h) {}
  double at(const Vec3d& x) const override {
    const Key k{std::bit_cast<uint64_t>(x.x), std::bit_cast<uint64_t>(x.y), std::bit_cast<uint64_t>(x.z)};
    const auto [it, fresh] = seen_.try_emplace(k, 0.0);
    if (fresh) it->second = h_.at(x);
    return it->second;
  }
  std::string describe() const override { return h_.describe(); }

 private:
  using Key = std::array<uint64_t, 3>;
  struct Hash {
    size_t operator()(const Key& k) const { return size_t((k[0] * 0x9E3779B97F4A7C15ull) ^ (k[1] * 0xC2B2AE3D27D4EB4Full) ^ (k[2] * 0x165667B19E3779F9ull)); }
  };
  const SizeField& h_;
  mutable std::unordered_map<Key, double, Hash> seen_;
};

class PinchField : public SizeField {
 public:
  PinchField(const SizeField& h, double finest, std::vector<PinchBall> balls) : h_(h), finest_(finest), balls_(std::move(balls)) {}
  double at(const Vec3d& x) const override {
    double in_ball = std::numeric_limits<double>::infinity();
    for (const auto& b : balls_) {
      const double dx = x.x - b.centre.x, dy = x.y - b.centre.y, dz = x.z - b.centre.z;
      if (dx * dx + dy * dy + dz * dz <= b.radius * b.radius) in_ball = std::min(in_ball, b.spacing);
    }
    return in_ball < std::numeric_limits<double>::infinity() ? in_ball : std::max(h_.at(x), finest_);
  }
  std::string describe() const override {
    char buf[96];
    std::snprintf(buf, sizeof buf, " refined at %zu pinch%s", balls_.size(), balls_.size() == 1 ? "" : "es");
    return h_.describe() + buf;
  }

 private:
  const SizeField& h_;
  double finest_;
  std::vector<PinchBall> balls_;
};

}  // namespace

std::unique_ptr<SizeField> parse_size_field(const std::string& arg) {
  std::string expr = arg;
  if (arg.find(':') == std::string::npos) {
    std::ifstream in(arg);
    if (!in) throw InputError("--size-field " + arg + ": neither an expression (const:H, point:..., plane:..., shell:...) nor a readable file");
    std::ostringstream ss;
    ss << in.rdbuf();
    expr = ss.str();
    while (!expr.empty() && std::isspace(static_cast<unsigned char>(expr.back()))) expr.pop_back();
    while (!expr.empty() && std::isspace(static_cast<unsigned char>(expr.front()))) expr.erase(expr.begin());
  }
  const auto parts = split(expr, ':');
  if (parts.empty()) throw InputError("--size-field: empty expression");
  const std::string& kind = parts[0];
  if (kind == "const") {
    if (parts.size() != 2) throw InputError("--size-field " + expr + ": expected const:H");
    const double h = number(parts[1], expr);
    if (!(h > 0)) throw InputError("--size-field " + expr + ": H must be > 0");
    return std::make_unique<ConstantField>(h, expr);
  }
  DistanceField::Kind k;
  size_t n = 0;
  if (kind == "point") k = DistanceField::Kind::Point, n = 3;
  else if (kind == "plane") k = DistanceField::Kind::Plane, n = 4;
  else if (kind == "shell") k = DistanceField::Kind::Shell, n = 4;
  else throw InputError("--size-field " + expr + ": unknown kind '" + kind + "' (const, point, plane, shell)");
  if (parts.size() != 4) throw InputError("--size-field " + expr + ": expected " + kind + ":GEOMETRY:H0:G");
  auto g = numbers(parts[1], n, expr);
  const double h0 = number(parts[2], expr), grade = number(parts[3], expr);
  if (!(h0 > 0) || !(grade >= 0)) throw InputError("--size-field " + expr + ": need H0 > 0 and G >= 0");
  if (k == DistanceField::Kind::Plane && g[0] == 0 && g[1] == 0 && g[2] == 0) throw InputError("--size-field " + expr + ": the plane's normal is zero");
  if (k == DistanceField::Kind::Shell && !(g[3] >= 0)) throw InputError("--size-field " + expr + ": the radius must be >= 0");
  return std::make_unique<DistanceField>(k, std::move(g), h0, grade, expr);
}

std::unique_ptr<SizeField> memoized_size_field(const SizeField& h) { return std::make_unique<MemoField>(h); }

std::unique_ptr<SizeField> pinch_size_field(const SizeField& h, double finest, std::vector<PinchBall> balls) {
  return std::make_unique<PinchField>(h, finest, std::move(balls));
}

std::unique_ptr<SizeField> curvature_size_field(const CutFunction& f, double c, double h_min, double h_max, double step) {
  return std::make_unique<CurvatureField>(f, c, h_min, h_max, step);
}

}  // namespace certimesh::stuffing
