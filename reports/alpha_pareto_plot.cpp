#include "reports/alpha_pareto_plot.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "geometry/errors.hpp"

namespace certimesh::reports {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
// Min columns are maximized (score +v), max columns minimized (score −v).
double sign_of(const std::string& column) { return column.rfind("min_", 0) == 0 ? 1.0 : -1.0; }

// A step of 1, 2 or 5 times a power of ten giving about `target` ticks over the span.
double nice_step(double span, int target) {
  const double raw = span / target;
  const double p = std::pow(10.0, std::floor(std::log10(raw)));
  for (double m : {1.0, 2.0, 5.0})
    if (m * p >= raw) return m * p;
  return 10 * p;
}

std::string num(double v, int decimals) {
  char b[48];
  std::snprintf(b, sizeof b, "%.*f", decimals, v);
  return b;
}

std::string escape(const std::string& s) {
  std::string o;
  for (char c : s) o += c == '<' ? "&lt;" : c == '>' ? "&gt;" : c == '&' ? "&amp;" : std::string(1, c);
  return o;
}

const char* const kColours[] = {"#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e", "#8c564b"};

}  // namespace

std::vector<std::array<double, 2>> certificate_staircase(const nlohmann::json& front) {
  const std::string first = front["pareto"][0], second = front["pareto"][1];
  const double s1 = sign_of(first), s2 = sign_of(second);
  double v_all = kInf, u_max = kInf;  // score-space bounds from the two ends
  std::vector<std::pair<double, double>> drops;  // (u_k, v_k): α with score2 ≥ u_k has score1 ≤ v_k
  for (const auto& st : front["steps"]) {
    if (st["no_alpha_beats"].is_null()) continue;
    const double x = st["no_alpha_beats"].get<double>();
    if (!st["constraint"].is_null()) drops.emplace_back(s2 * st["constraint"]["value"].get<double>(), s1 * x);
    else if (st["optimized"] == first) v_all = std::min(v_all, s1 * x);
    else u_max = std::min(u_max, s2 * x);
  }
  if (!std::isfinite(v_all) || !std::isfinite(u_max)) return {};
  std::sort(drops.begin(), drops.end());
  std::vector<std::array<double, 2>> out;  // in score space first
  double v = v_all;
  for (const auto& [u, vk] : drops) {
    if (u >= u_max || vk >= v) continue;
    out.push_back({u, v});
    v = vk;
    out.push_back({u, v});
  }
  out.push_back({u_max, v});
  for (auto& c : out) c = {s2 * c[0], s1 * c[1]};
  return out;
}

std::string pareto_svg(const std::vector<nlohmann::json>& fronts) {
  if (fronts.empty()) throw InputError("--plot: no front to plot");
  const auto cols = fronts[0]["pareto"];
  for (const auto& f : fronts)
    if (f["pareto"] != cols) throw InputError("--plot: the fronts do not share the same two columns");
  const std::string first = cols[0], second = cols[1];
  // The data range: proven points, thesis rows and certificate corners.
  double x0 = kInf, x1 = -kInf, y0 = kInf, y1 = -kInf;
  const auto grow = [&](double x, double y) {
    if (!std::isfinite(x) || !std::isfinite(y)) return;
    x0 = std::min(x0, x), x1 = std::max(x1, x), y0 = std::min(y0, y), y1 = std::max(y1, y);
  };
  for (const auto& f : fronts) {
    for (const auto& p : f["front"]) grow(p["second"], p["first"]);
    for (const auto& t : f["thesis_rows"])
      if (!t["first"].is_null() && !t["second"].is_null()) grow(t["second"], t["first"]);
    for (const auto& c : certificate_staircase(f)) grow(c[0], c[1]);
  }
  if (!(x0 <= x1)) throw InputError("--plot: the fronts hold no proven point");
  const double xs = std::max(x1 - x0, 0.01), ys = std::max(y1 - y0, 0.01);
  x0 -= 0.08 * xs, x1 += 0.08 * xs, y0 -= 0.08 * ys, y1 += 0.08 * ys;
  const double W = 760, H = 520, L = 80, R = 250, T = 40, B = 60;  // canvas and margins (legend on the right)
  const double pw = W - L - R, ph = H - T - B;
  const auto X = [&](double x) { return L + (x - x0) / (x1 - x0) * pw; };
  const auto Y = [&](double y) { return T + (y1 - y) / (y1 - y0) * ph; };
  const auto clampx = [&](double x) { return std::clamp(x, x0, x1); };
  const auto clampy = [&](double y) { return std::clamp(y, y0, y1); };
  std::ostringstream s;
  s << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W << " " << H
    << "\" font-family=\"sans-serif\" font-size=\"12\">\n";
  s << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  s << "<text x=\"" << L + pw / 2 << "\" y=\"22\" text-anchor=\"middle\" font-size=\"14\">Proven Pareto fronts of α: " << escape(first) << " vs "
    << escape(second) << "</text>\n";
  // Axes, ticks, grid, labels.
  s << "<rect x=\"" << L << "\" y=\"" << T << "\" width=\"" << pw << "\" height=\"" << ph << "\" fill=\"none\" stroke=\"black\"/>\n";
  for (int axis = 0; axis < 2; ++axis) {
    const double lo = axis == 0 ? x0 : y0, hi = axis == 0 ? x1 : y1;
    const double step = nice_step(hi - lo, 6);
    const int decimals = std::max(0, int(-std::floor(std::log10(step) + 1e-9)));
    for (double v = std::ceil(lo / step) * step; v <= hi + 1e-12; v += step) {
      if (axis == 0) {
        s << "<line x1=\"" << X(v) << "\" y1=\"" << T << "\" x2=\"" << X(v) << "\" y2=\"" << T + ph << "\" stroke=\"#e5e5e5\"/>\n";
        s << "<line x1=\"" << X(v) << "\" y1=\"" << T + ph << "\" x2=\"" << X(v) << "\" y2=\"" << T + ph + 5 << "\" stroke=\"black\"/>\n";
        s << "<text x=\"" << X(v) << "\" y=\"" << T + ph + 19 << "\" text-anchor=\"middle\">" << num(v, decimals) << "</text>\n";
      } else {
        s << "<line x1=\"" << L << "\" y1=\"" << Y(v) << "\" x2=\"" << L + pw << "\" y2=\"" << Y(v) << "\" stroke=\"#e5e5e5\"/>\n";
        s << "<line x1=\"" << L - 5 << "\" y1=\"" << Y(v) << "\" x2=\"" << L << "\" y2=\"" << Y(v) << "\" stroke=\"black\"/>\n";
        s << "<text x=\"" << L - 8 << "\" y=\"" << Y(v) + 4 << "\" text-anchor=\"end\">" << num(v, decimals) << "</text>\n";
      }
    }
  }
  const auto sense = [](const std::string& c) { return sign_of(c) > 0 ? "maximized" : "minimized"; };
  s << "<text x=\"" << L + pw / 2 << "\" y=\"" << H - 15 << "\" text-anchor=\"middle\">" << escape(second) << " (degrees, " << sense(second)
    << ")</text>\n";
  s << "<text transform=\"translate(22," << T + ph / 2 << ") rotate(-90)\" text-anchor=\"middle\">" << escape(first) << " (degrees, " << sense(first)
    << ")</text>\n";
  // Series.
  double ly = T + 10;
  const double lx = L + pw + 20;
  for (size_t i = 0; i < fronts.size(); ++i) {
    const auto& f = fronts[i];
    const std::string colour = kColours[i % (sizeof kColours / sizeof *kColours)];
    const auto stairs = certificate_staircase(f);
    if (!stairs.empty()) {
      s << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-dasharray=\"5,4\" stroke-width=\"1.2\" points=\"";
      // From the plot's edge at the first corner's height, to the bottom after the last.
      const double edge = sign_of(second) > 0 ? x0 : x1;
      s << X(edge) << "," << Y(clampy(stairs.front()[1])) << " ";
      for (const auto& c : stairs) s << X(clampx(c[0])) << "," << Y(clampy(c[1])) << " ";
      s << X(clampx(stairs.back()[0])) << "," << Y(sign_of(first) > 0 ? y0 : y1) << "\"/>\n";
    }
    std::vector<std::array<double, 2>> pts;
    for (const auto& p : f["front"]) pts.push_back({p["second"], p["first"]});
    std::sort(pts.begin(), pts.end());
    if (pts.size() > 1) {
      s << "<polyline fill=\"none\" stroke=\"" << colour << "\" stroke-width=\"1.5\" points=\"";
      for (const auto& p : pts) s << X(p[0]) << "," << Y(p[1]) << " ";
      s << "\"/>\n";
    }
    for (const auto& p : pts) s << "<circle cx=\"" << X(p[0]) << "\" cy=\"" << Y(p[1]) << "\" r=\"3.5\" fill=\"" << colour << "\"/>\n";
    for (const auto& t : f["thesis_rows"]) {
      if (t["first"].is_null() || t["second"].is_null()) continue;
      const double cx = X(t["second"].get<double>()), cy = Y(t["first"].get<double>());
      s << "<path d=\"M" << cx << "," << cy - 6 << " L" << cx + 6 << "," << cy << " L" << cx << "," << cy + 6 << " L" << cx - 6 << "," << cy
        << " Z\" fill=\"white\" stroke=\"" << colour << "\" stroke-width=\"1.5\"/>\n";
      s << "<text x=\"" << cx + 8 << "\" y=\"" << cy - 6 << "\" fill=\"" << colour << "\">row " << t["row"].get<int>() << "</text>\n";
    }
    // Legend: the setting's front, its certificate, its thesis rows.
    const std::string name = f["setting"];
    s << "<text x=\"" << lx << "\" y=\"" << ly << "\" font-weight=\"bold\" fill=\"" << colour << "\">" << escape(name) << "</text>\n";
    ly += 16;
    s << "<line x1=\"" << lx << "\" y1=\"" << ly - 4 << "\" x2=\"" << lx + 22 << "\" y2=\"" << ly - 4 << "\" stroke=\"" << colour
      << "\" stroke-width=\"1.5\"/><circle cx=\"" << lx + 11 << "\" cy=\"" << ly - 4 << "\" r=\"3.5\" fill=\"" << colour << "\"/>\n";
    s << "<text x=\"" << lx + 28 << "\" y=\"" << ly << "\">proven front (1e-5° points)</text>\n";
    ly += 16;
    s << "<line x1=\"" << lx << "\" y1=\"" << ly - 4 << "\" x2=\"" << lx + 22 << "\" y2=\"" << ly - 4 << "\" stroke=\"" << colour
      << "\" stroke-dasharray=\"5,4\"/>\n";
    s << "<text x=\"" << lx + 28 << "\" y=\"" << ly << "\">certificate: no α beyond</text>\n";
    ly += 16;
    s << "<path d=\"M" << lx + 11 << "," << ly - 10 << " L" << lx + 17 << "," << ly - 4 << " L" << lx + 11 << "," << ly + 2 << " L" << lx + 5 << ","
      << ly - 4 << " Z\" fill=\"white\" stroke=\"" << colour << "\" stroke-width=\"1.5\"/>\n";
    s << "<text x=\"" << lx + 28 << "\" y=\"" << ly << "\">Table 3.1 rows (thesis α)</text>\n";
    ly += 26;
  }
  s << "</svg>\n";
  return s.str();
}

}  // namespace certimesh::reports
