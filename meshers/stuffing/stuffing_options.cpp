#include "meshers/stuffing/stuffing_options.hpp"

#include <cmath>
#include <string>

#include "geometry/errors.hpp"

namespace certimesh::stuffing {

void validate(const StuffingOptions& o) {
  if (!(o.spacing > 0) || !std::isfinite(o.spacing)) throw InputError("spacing H must be a positive number, got " + std::to_string(o.spacing));
  const auto alpha_ok = [](double a) { return a > 0 && a <= 0.5; };
  if (!alpha_ok(o.alpha_long)) throw InputError("alpha_long must lie in (0, 0.5], got " + std::to_string(o.alpha_long));
  if (!alpha_ok(o.alpha_short)) throw InputError("alpha_short must lie in (0, 0.5], got " + std::to_string(o.alpha_short));
  if (!(o.bisection_tolerance > 0) || !(o.bisection_tolerance < 1)) throw InputError("bisection tolerance must lie in (0, 1)");
  for (int a = 0; a < 3; ++a)
    if (!std::isfinite(o.origin[a])) throw InputError("lattice origin must be finite");
  if (o.graded_max_level != -1 && o.graded_max_level < 1)
    throw InputError("--max-level must be at least 1 (level 0 is the leaves: the uniform mesher), got " + std::to_string(o.graded_max_level));
  if (o.graded_grading_rate != -1 && (o.graded_grading_rate < 1 || o.graded_grading_rate > 64))
    throw InputError("--grading-rate must be a number of layers from 1 to 64, got " + std::to_string(o.graded_grading_rate));
  if (o.double_sided && !o.box) throw InputError("--double-sided needs --box X0,Y0,Z0,X1,Y1,Z1");
  if (o.box) {
    for (int a = 0; a < 3; ++a)
      if (!(o.box->first[a] < o.box->second[a]) || !std::isfinite(o.box->first[a]) || !std::isfinite(o.box->second[a]))
        throw InputError("--box needs X0 < X1, Y0 < Y1, Z0 < Z1");
  }
}

WarpingRule warping_rule(const StuffingOptions& o) { return WarpingRule(o.alpha_long, o.alpha_short, o.ordered_warping, o.warping); }

double corollary5_omega_v(double al, double as) {
  return std::max(std::sqrt(al * al + al + 5.0 / 16.0), 0.5 * std::sqrt(3 * as * as + 3 * as + 5.0 / 4.0));
}

}  // namespace certimesh::stuffing
