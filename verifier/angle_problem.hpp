// Angle subproblems of the Table 3.2 proof, built from enumerated cases.
//
// Dihedral angle at edge ab of tetrahedron abcd (formula 3.1): once the four vertices are
// proven never coplanar over the case (the triple product is multilinear in the four
// parameters, so its 16 corners decide), the extremes over c and d lie at their segment
// ends; each of the ≤4 end combinations is a subproblem over a's and b's parameters.
// Plane angle ∠bac (formula 3.2): a subproblem over a's, b's and c's parameters.
// Cases are enumerated without symmetry. Subproblems that are congruent — equal up to the 48
// signed axis permutations and lattice translations, which preserve edge lengths and so
// the α each segment end uses — have the same angle range and are solved once; each class
// keeps its first member (in enumeration order), untransformed, as the one it reports.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "cases/enumerator.hpp"
#include "verifier/alpha/alpha_box.hpp"

namespace certimesh::verifier {

enum class AngleKind : uint8_t { Dihedral, Plane };
enum class Column : uint8_t { MinDihedral, MaxDihedral, MinPlane, MaxPlane, MinExposedPlane, MaxExposedPlane };
inline constexpr int kColumns = 6;
const char* column_name(Column c);  // "min_dihedral", ...

struct AngleProblem {
  AngleKind kind{};
  // Dihedral: vertices a, b, c, d (c, d reduced to points). Plane: a (apex), b, c.
  std::array<cases::Segment, 4> seg{};
  bool exposed = false;  // plane angle of a face that can lie on the boundary
  int case_index = 0;    // into the enumeration's cases
  int8_t at[4] = {0, 0, 0, 0};  // which tetrahedron vertices the segments belong to
  int8_t endpoint[4] = {-1, -1, -1, -1};  // for c, d: which end (0 lo, 1 hi) was taken
};

// A case whose vertices can become coplanar: its dihedral angles reach 0° and 180° in the
// closure, so the dihedral columns have no bound.
struct DegenerateCase {
  int case_index;
  std::array<int, 4> corner;  // segment ends (0 lo / 1 hi) where the triple product is ≤ 0
};

struct ProblemSet {
  // One representative per congruence class; `exposed` holds, per class with an exposed
  // member, the first exposed member.
  std::vector<AngleProblem> dihedral, plane, exposed;
  std::vector<DegenerateCase> degenerate;
  int64_t case_classes = 0;  // cases left after merging congruent ones
  std::vector<int> case_representatives;  // the first case of each class (enumeration order)
  int64_t dihedral_before_merge = 0, plane_before_merge = 0;
};

ProblemSet build_problems(const cases::Enumeration& en, const cases::RowSpec& row);

// The same for every α of a box (of the enumeration's regime): a case is degenerate when
// its triple product is not proven positive for every α in the box. check_degenerate =
// false keeps every case's dihedral subproblems and lists no degenerate case: the
// structural set, for callers that decide degeneracy per α with degenerate_cases(). Where
// that finds none at α, the structural set is exactly build_problems(en, α)'s.
ProblemSet build_problems(const cases::Enumeration& en, const alpha::AlphaBox& box, bool check_degenerate = true);

// The case classes (by representative) whose four vertices are not proven never coplanar
// for every α in the box.
std::vector<DegenerateCase> degenerate_cases(const cases::Enumeration& en, const std::vector<int>& case_representatives, const alpha::AlphaBox& box);

// The subproblems of one case, in the order build_problems makes them (before any merge):
// dihedral: for each edge of kTetEdges, c and d at each end of their segments; plane: for
// each face of kTetFaces, each corner as the apex (exposed: the face can be exposed).
std::vector<AngleProblem> dihedral_subproblems(const cases::TetCase& c, int case_index);
std::vector<AngleProblem> plane_subproblems(const cases::TetCase& c, int case_index);

// The congruence-class keys build_problems merges by: equal keys, congruent cases
// (subproblems) with the same angle ranges. Exposed for the certificate writer, which
// records each member's class and the transform onto the class's representative.
using CaseKey = std::array<int8_t, 4 * 12 + 1>;
using SubproblemKey = std::array<int8_t, 56>;
CaseKey case_congruence_key(const cases::TetCase& c);
SubproblemKey subproblem_congruence_key(const AngleProblem& p);

}  // namespace certimesh::verifier
