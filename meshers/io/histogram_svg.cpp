#include "meshers/io/histogram_svg.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <functional>

#include "meshers/io/output_file.hpp"

namespace certimesh {

namespace {

std::string xml_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    switch (c) {
      case '&': o += "&amp;"; break;
      case '<': o += "&lt;"; break;
      case '>': o += "&gt;"; break;
      case '"': o += "&quot;"; break;
      default: o += c;
    }
  }
  return o;
}

// Smallest 1, 2 or 5 times a power of ten that is >= v (v >= 1).
double nice_ceil(double v) {
  const double p = std::pow(10.0, std::floor(std::log10(v)));
  for (double m : {1.0, 2.0, 5.0, 10.0})
    if (m * p >= v) return m * p;
  return 10 * p;
}

}  // namespace

std::string dihedral_histogram_svg(const MeshQuality& q, const std::string& title) {
  constexpr double W = 720, H = 430, L = 70, R = 690, T = 50, B = 350;
  constexpr double bin_w = (R - L) / 90.0;
  const auto& h = q.dihedral_histogram_2deg;
  std::vector<int64_t> sorted(h.begin(), h.end());
  std::sort(sorted.begin(), sorted.end(), std::greater<>());
  // Full scale: a little above the seventh-tallest bin, or the tallest divided by 20 if that
  // is larger. Stuffed meshes put most angles at exactly 45°, 60° and 90° (a few bins); those
  // peaks are clipped in blue and drawn in red at 1/20, so the tails — the angles that
  // matter — stay readable, as in the thesis's Fig. 3.7.
  const double ymax = nice_ceil(std::max({1.0, double(sorted[0]) / 20.0, 1.15 * double(sorted[6])}));
  const auto y_of = [&](double count) { return B - std::min(count, ymax) / ymax * (B - T); };
  const auto x_of = [&](double deg) { return L + deg / 180.0 * (R - L); };

  std::string s;
  auto out = std::back_inserter(s);
  fmt::format_to(out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
  fmt::format_to(out, "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{0}\" height=\"{1}\" viewBox=\"0 0 {0} {1}\" "
      "font-family=\"sans-serif\" font-size=\"12\">\n", W, H);
  fmt::format_to(out, "<rect width=\"{}\" height=\"{}\" fill=\"white\"/>\n", W, H);
  fmt::format_to(out, "<text x=\"{}\" y=\"28\" text-anchor=\"middle\" font-size=\"15\">{}</text>\n", (L + R) / 2, xml_escape(title));

  // Bars: blue at full scale (clipped), red at 1/20 over the bins that were clipped.
  fmt::format_to(out, "<g fill=\"#2b5fd9\">\n");
  for (int i = 0; i < 90; ++i)
    if (h[size_t(i)] > 0)
      fmt::format_to(out, "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\"/>\n", x_of(2 * i) + 0.5, y_of(double(h[size_t(i)])),
          bin_w - 1, B - y_of(double(h[size_t(i)])));
  fmt::format_to(out, "</g>\n<g fill=\"#d62728\">\n");
  for (int i = 0; i < 90; ++i)
    if (double(h[size_t(i)]) > ymax) {
      const double y = y_of(double(h[size_t(i)]) / 20.0);
      fmt::format_to(out, "<rect x=\"{:.2f}\" y=\"{:.2f}\" width=\"{:.2f}\" height=\"{:.2f}\"/>\n", x_of(2 * i) + 0.5, y, bin_w - 1, B - y);
    }
  fmt::format_to(out, "</g>\n");

  // Axes and ticks: every 30° on x, five steps of the full scale on y.
  fmt::format_to(out, "<g stroke=\"black\" fill=\"none\">\n<path d=\"M{0} {1} V{2} H{3}\"/>\n", L, T, B, R);
  for (int d = 0; d <= 180; d += 30) fmt::format_to(out, "<path d=\"M{0:.2f} {1} v5\"/>\n", x_of(d), B);
  for (int k = 0; k <= 5; ++k) fmt::format_to(out, "<path d=\"M{0} {1:.2f} h-5\"/>\n", L, B - k * (B - T) / 5);
  fmt::format_to(out, "</g>\n<g text-anchor=\"middle\">\n");
  for (int d = 0; d <= 180; d += 30) fmt::format_to(out, "<text x=\"{:.2f}\" y=\"{}\">{}°</text>\n", x_of(d), B + 18, d);
  fmt::format_to(out, "</g>\n<g text-anchor=\"end\">\n");
  for (int k = 0; k <= 5; ++k) fmt::format_to(out, "<text x=\"{}\" y=\"{:.2f}\">{}</text>\n", L - 8, B - k * (B - T) / 5 + 4, ymax * k / 5);
  fmt::format_to(out, "</g>\n");

  // Extremes.
  const bool have = !std::isnan(q.dihedral_deg.min);
  if (have)
    for (const auto& [deg, name] : {std::pair{q.dihedral_deg.min, "min"}, std::pair{q.dihedral_deg.max, "max"}}) {
      fmt::format_to(out, "<path d=\"M{0:.2f} {1} V{2}\" stroke=\"#444\" stroke-dasharray=\"4 3\" fill=\"none\"/>\n", x_of(deg), T, B);
      fmt::format_to(out, "<text x=\"{:.2f}\" y=\"{}\" text-anchor=\"middle\" fill=\"#444\">{} {:.2f}°</text>\n", x_of(deg), T - 6, name, deg);
    }

  // Legend and caption.
  fmt::format_to(out, "<rect x=\"{}\" y=\"{}\" width=\"10\" height=\"10\" fill=\"#2b5fd9\"/>"
      "<text x=\"{}\" y=\"{}\">angles per 2° bin</text>\n", R - 170, T + 6, R - 155, T + 15);
  fmt::format_to(out, "<rect x=\"{}\" y=\"{}\" width=\"10\" height=\"10\" fill=\"#d62728\"/>"
      "<text x=\"{}\" y=\"{}\">red: multiply height by 20</text>\n", R - 170, T + 24, R - 155, T + 33);
  fmt::format_to(out, "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">Dihedral angles of {} tetrahedra in 2° intervals; multiply the "
      "heights of the red bars by 20.</text>\n", (L + R) / 2, B + 44, q.tetrahedra);
  if (have)
    fmt::format_to(out, "<text x=\"{}\" y=\"{}\" text-anchor=\"middle\">The extreme dihedral angles are {:.2f}° and {:.2f}°.</text>\n",
        (L + R) / 2, B + 62, q.dihedral_deg.min, q.dihedral_deg.max);
  fmt::format_to(out, "</svg>\n");
  return s;
}

void write_dihedral_histogram_svg(const MeshQuality& q, const std::string& path, const std::string& title) {
  OutputFile f(path);
  f.write(dihedral_histogram_svg(q, title));
  f.close();
}

}  // namespace certimesh
