#include "verifier/alpha/setting.hpp"

#include "cases/graded_cases.hpp"
#include "meshers/stuffing/stencil_table.hpp"

namespace certimesh::verifier::alpha {

std::string Setting::str() const {
  std::string s = safe ? "safe" : "unsafe";
  s += ordered_warping ? ", ordered warping" : ", any order";
  s += double_sided ? ", double-sided" : ", single-sided";
  if (graded) s += ", graded (diagonal extra octants)";
  return s;
}

cases::RowSpec spec_at(const Setting& s, double alpha_long, double alpha_short) {
  cases::RowSpec r;
  r.alpha_long = alpha_long;
  r.alpha_short = alpha_short;
  r.ordered_warping = s.ordered_warping;
  r.double_sided = s.double_sided;
  return r;
}

RegimeModel build_regime_model(const Setting& s, Regime r) {
  RegimeModel m;
  m.setting = s;
  m.regime = r;
  // Any α of the regime enumerates the same cases; these are two of them.
  m.reference = spec_at(s, 0.2, r == Regime::Midpoint ? 0.5 : 0.3);
  const AlphaBox at = AlphaBox::point(m.reference.alpha_long, m.reference.alpha_short);
  CasePart uniform;
  uniform.name = "uniform";
  uniform.enumeration = cases::enumerate_cases(stuffing::StencilTable::standard(), m.reference, false);
  uniform.problems = build_problems(uniform.enumeration, at, false);
  m.parts.push_back(std::move(uniform));
  if (s.graded) {
    cases::GradedSpec diagonal;
    diagonal.diagonal_octants = true;
    CasePart ext;
    ext.name = "graded-diagonal";
    ext.enumeration = cases::enumerate_graded_cases(m.reference, diagonal);
    ext.problems = build_problems(ext.enumeration, at, false);
    m.parts.push_back(std::move(ext));
  }
  return m;
}

const std::vector<AngleProblem>& column_problems(const CasePart& part, Column c) {
  switch (c) {
    case Column::MinDihedral:
    case Column::MaxDihedral: return part.problems.dihedral;
    case Column::MinPlane:
    case Column::MaxPlane: return part.problems.plane;
    default: return part.problems.exposed;
  }
}

}  // namespace certimesh::verifier::alpha
