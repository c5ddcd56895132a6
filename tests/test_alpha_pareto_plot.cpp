// reports/alpha_pareto_plot.cpp: the certificate staircase read from a front's JSON, and the
// SVG's structure (axes with ticks and labels, legend, thesis rows) on a synthetic front.
#include "reports/alpha_pareto_plot.hpp"

#include <gtest/gtest.h>

#include "geometry/errors.hpp"

using namespace certimesh;

namespace {

nlohmann::json front() {
  nlohmann::json j;
  j["pareto"] = {"min_dihedral", "max_dihedral"};
  j["setting"] = "unsafe, any order, single-sided";
  j["front"] = {{{"first", 10.0}, {"second", 160.0}}, {{"first", 9.0}, {"second", 158.0}}};
  j["thesis_rows"] = {{{"row", 2}, {"first", 9.5}, {"second", 161.0}}};
  const auto step = [](const char* opt, nlohmann::json c, double x) { return nlohmann::json{{"optimized", opt}, {"constraint", c}, {"no_alpha_beats", x}}; };
  j["steps"] = {step("max_dihedral", nullptr, 157.5), step("min_dihedral", {{"column", "max_dihedral"}, {"at_most", true}, {"value", 159.0}}, 9.4),
                step("min_dihedral", nullptr, 10.2)};
  return j;
}

}  // namespace

TEST(AlphaParetoPlot, StaircaseFollowsTheCertificates) {
  // x = max dihedral (minimized): no α below 157.5; with max ≤ 159 min ≤ 9.4; any α min ≤ 10.2.
  const auto s = reports::certificate_staircase(front());
  ASSERT_EQ(s.size(), 3u);
  EXPECT_EQ(s[0], (std::array<double, 2>{159.0, 10.2}));
  EXPECT_EQ(s[1], (std::array<double, 2>{159.0, 9.4}));
  EXPECT_EQ(s[2], (std::array<double, 2>{157.5, 9.4}));
  auto open = front();
  open["steps"][0]["no_alpha_beats"] = nullptr;
  EXPECT_TRUE(reports::certificate_staircase(open).empty());
}

TEST(AlphaParetoPlot, WritesAxesTicksLegendAndRows) {
  auto other = front();
  other["setting"] = "safe, any order, single-sided";
  const std::string svg = reports::pareto_svg({front(), other});
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  for (const char* needle : {">158<", ">160<", ">10.0<", "max_dihedral (degrees, minimized)", "min_dihedral (degrees, maximized)", "row 2",
                             "unsafe, any order, single-sided", "safe, any order, single-sided", "stroke-dasharray", "</svg>"})
    EXPECT_NE(svg.find(needle), std::string::npos) << needle;
  auto wrong = front();
  wrong["pareto"] = {"min_plane", "max_plane"};
  EXPECT_THROW(reports::pareto_svg({front(), wrong}), InputError);
  EXPECT_THROW(reports::pareto_svg({}), InputError);
}
