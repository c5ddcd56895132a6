#include "meshers/domains/lattice_config.hpp"

#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "geometry/bcc_lattice.hpp"
#include "geometry/errors.hpp"

namespace certimesh {
namespace {

using Key = std::array<int64_t, 3>;
Key key(const Vec3i& p) { return {p.x, p.y, p.z}; }

bool is_grid_edge(const Vec3i& a, const Vec3i& b) { return bcc::direction_index(b - a) >= 0; }

class LatticeConfigFunction final : public CutFunction {
 public:
  LatticeConfigFunction(LatticeConfig c, double h) : c_(std::move(c)), half_(0.5 * h) {
    bool first = true;
    for (const auto& [p, v] : c_.values)
      for (int a = 0; a < 3; ++a) {
        if (first) lo_[a] = hi_[a] = double(p[a]);
        lo_[a] = std::min(lo_[a], double(p[a]));
        hi_[a] = std::max(hi_[a], double(p[a]));
        if (a == 2) first = false;
      }
  }
  double value(const Vec3d& p) const override {
    Vec3i q;
    if (!lattice_point(p, &q)) return -1;
    const auto it = c_.values.find(key(q));
    return it == c_.values.end() ? -1.0 : it->second;
  }
  Box3 bounds() const override {
    // Unlisted points are −1: two cells beyond the listed ones nothing is positive.
    return {{half_ * (lo_[0] - 4), half_ * (lo_[1] - 4), half_ * (lo_[2] - 4)}, {half_ * (hi_[0] + 4), half_ * (hi_[1] + 4), half_ * (hi_[2] + 4)}};
  }
  std::vector<Vec3d> seeds() const override {
    std::vector<Vec3d> s;
    for (const auto& [p, v] : c_.values)
      if (v >= 0) s.push_back({half_ * double(p[0]), half_ * double(p[1]), half_ * double(p[2])});
    return s;
  }
  std::optional<double> crossing(const Vec3d& a, const Vec3d& b) const override {
    Vec3i qa, qb;
    if (!lattice_point(a, &qa) || !lattice_point(b, &qb)) return std::nullopt;
    const bool forward = key(qa) < key(qb);
    const auto it = c_.cuts.find(forward ? std::make_pair(key(qa), key(qb)) : std::make_pair(key(qb), key(qa)));
    if (it != c_.cuts.end()) return forward ? it->second : 1 - it->second;
    const double fa = value(a), fb = value(b);
    return fa / (fa - fb);
  }
  std::string describe() const override {
    return "lattice configuration (" + std::to_string(c_.values.size()) + " points, " + std::to_string(c_.cuts.size()) + " cuts)";
  }

 private:
  bool lattice_point(const Vec3d& p, Vec3i* q) const {
    for (int a = 0; a < 3; ++a) {
      const double u = p[a] / half_;
      const double r = std::nearbyint(u);
      if (std::fabs(u - r) > 1e-9) return false;
      (*q)[a] = int64_t(r);
    }
    return bcc::is_lattice_point(*q);
  }
  LatticeConfig c_;
  double half_;
  double lo_[3] = {0, 0, 0}, hi_[3] = {0, 0, 0};
};

Vec3i ints3(const nlohmann::json& a, size_t at, const std::string& where) {
  Vec3i v;
  for (int k = 0; k < 3; ++k) {
    if (!a[at + k].is_number_integer()) throw InputError(where + ": coordinates must be integers (doubled lattice coordinates)");
    v[k] = a[at + k].get<int64_t>();
    if (std::llabs(v[k]) > 1000000) throw InputError(where + ": coordinate out of range");
  }
  return v;
}

}  // namespace

void LatticeConfig::set_cut(const Vec3i& a, const Vec3i& b, double t) {
  if (key(a) < key(b)) cuts[{key(a), key(b)}] = t;
  else cuts[{key(b), key(a)}] = 1 - t;
}

std::string LatticeConfig::to_json() const {
  nlohmann::json j;
  j["points"] = nlohmann::json::array();
  for (const auto& [p, v] : values) j["points"].push_back({p[0], p[1], p[2], v});
  j["cuts"] = nlohmann::json::array();
  for (const auto& [e, t] : cuts) j["cuts"].push_back({e.first[0], e.first[1], e.first[2], e.second[0], e.second[1], e.second[2], t});
  j["order"] = nlohmann::json::array();
  for (const auto& p : order) j["order"].push_back({p.x, p.y, p.z});
  if (on_graded_surface())
    j["graded_surface"] = {{"size_field", graded_surface.size_field}, {"top_level", graded_surface.top_level}, {"grid", stuffing::grid_family_name(graded_surface.grid)}};
  return j.dump();
}

LatticeConfig parse_lattice_config(const std::string& text, const std::string& where) {
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where + ": not valid JSON: " + e.what());
  }
  if (!j.is_object() || !j.contains("points") || !j["points"].is_array()) throw InputError(where + ": expected an object with a \"points\" array");
  LatticeConfig c;
  if (j.contains("graded_surface")) {
    const auto& g = j["graded_surface"];
    if (!g.is_object() || !g.contains("size_field") || !g["size_field"].is_string() || g["size_field"].get<std::string>().empty() ||
        !g.contains("top_level") || !g["top_level"].is_number_integer())
      throw InputError(where + ": \"graded_surface\" must be {\"size_field\": EXPR, \"top_level\": N, \"grid\": \"red-green\" | \"kuhn\" (optional)}");
    c.graded_surface = {g["size_field"].get<std::string>(), g["top_level"].get<int>(), stuffing::GridFamily::RedGreen};
    if (c.graded_surface.top_level < 0 || c.graded_surface.top_level > 12) throw InputError(where + ": graded_surface top_level must be in 0..12");
    for (const auto& [k, v] : g.items())
      if (k != "size_field" && k != "top_level" && k != "grid") throw InputError(where + ": graded_surface has an unknown key \"" + k + "\"");
    if (g.contains("grid")) {
      const auto f = g["grid"].is_string() ? stuffing::parse_grid_family(g["grid"].get<std::string>()) : std::nullopt;
      if (!f) throw InputError(where + ": graded_surface grid must be \"red-green\" or \"kuhn\"");
      c.graded_surface.grid = *f;
    }
  }
  size_t n = 0;
  for (const auto& p : j["points"]) {
    const std::string at = where + ": points[" + std::to_string(n++) + "]";
    if (!p.is_array() || p.size() != 4 || !p[3].is_number()) throw InputError(at + ": expected [i, j, k, value]");
    const Vec3i q = ints3(p, 0, at);
    if (!bcc::is_lattice_point(q)) throw InputError(at + ": (" + std::to_string(q.x) + "," + std::to_string(q.y) + "," + std::to_string(q.z) + ") is not a BCC lattice point (coordinates of mixed parity)");
    const double v = p[3].get<double>();
    if (!std::isfinite(v)) throw InputError(at + ": value must be finite");
    if (!c.values.emplace(key(q), v).second) throw InputError(at + ": point listed twice");
  }
  if (j.contains("cuts")) {
    if (!j["cuts"].is_array()) throw InputError(where + ": \"cuts\" must be an array");
    n = 0;
    for (const auto& e : j["cuts"]) {
      const std::string at = where + ": cuts[" + std::to_string(n++) + "]";
      if (!e.is_array() || e.size() != 7 || !e[6].is_number()) throw InputError(at + ": expected [i1, j1, k1, i2, j2, k2, t]");
      const Vec3i a = ints3(e, 0, at), b = ints3(e, 3, at);
      if (!bcc::is_lattice_point(a) || !bcc::is_lattice_point(b) || a == b || (!c.on_graded_surface() && !is_grid_edge(a, b)))
        throw InputError(at + (c.on_graded_surface() ? ": not two distinct lattice points" : ": not an edge of the BCC grid"));
      const double t = e[6].get<double>();
      if (!(t > 0 && t < 1)) throw InputError(at + ": t must lie strictly between 0 and 1");
      const auto k = key(a) < key(b) ? std::make_pair(key(a), key(b)) : std::make_pair(key(b), key(a));
      if (c.cuts.count(k)) throw InputError(at + ": edge listed twice");
      c.set_cut(a, b, t);
    }
  }
  if (j.contains("order")) {
    if (!j["order"].is_array()) throw InputError(where + ": \"order\" must be an array");
    n = 0;
    for (const auto& p : j["order"]) {
      const std::string at = where + ": order[" + std::to_string(n++) + "]";
      if (!p.is_array() || p.size() != 3) throw InputError(at + ": expected [i, j, k]");
      const Vec3i q = ints3(p, 0, at);
      if (!bcc::is_lattice_point(q)) throw InputError(at + ": not a BCC lattice point");
      c.order.push_back(q);
    }
  }
  // A listed cut must sit on an edge whose ends have opposite signs, or it is meaningless.
  for (const auto& [e, t] : c.cuts) {
    const auto va = c.values.count(e.first) ? c.values.at(e.first) : -1.0, vb = c.values.count(e.second) ? c.values.at(e.second) : -1.0;
    if (!((va > 0 && vb < 0) || (va < 0 && vb > 0))) throw InputError(where + ": a cut is listed on an edge whose ends do not have opposite signs");
  }
  if (c.values.empty()) throw InputError(where + ": no points");
  return c;
}

LatticeConfig read_lattice_config(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_lattice_config(ss.str(), path);
}

CutFunctionPtr make_lattice_config_function(const LatticeConfig& config, double h) {
  return std::make_shared<LatticeConfigFunction>(config, h);
}

}  // namespace certimesh
