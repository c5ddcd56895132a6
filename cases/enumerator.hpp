// The case enumerator (thesis §3.3): every output tetrahedron of the mesher's stencil table,
// with every combination of vertex placements the warping rules allow.
//
// Input is the StencilTable the meshers use — never a copy. Symmetry group: translations by
// 2Z³ in doubled coordinates only (the table is already per even anchor, so each of the
// 12 orientations is enumerated); no rotation or reflection is used, because the Parity
// Rule is not invariant under them, and translation by (1,1,1) swaps its sense.
//
// Constraints, each a named rule that can be switched off to show what it excludes:
//   signed-vertices-fixed    + and − vertices are not warped (they sit at lattice points)
//   cut-central-part         a surviving cut point lies on its edge's central part [α, 1−α]
//   no-cut-beside-warped     no cut point on an edge adjoining a warped vertex: a BCC vertex
//                            of a stencil tetrahedron at an end of one of its cut points'
//                            edges is not warped. Implied by the labels (a cut edge has ±
//                            ends) while signed-vertices-fixed holds; an explicit check so
//                            that it binds when that rule is off
//   no-mutual-warp           two vertices sharing an edge do not both warp toward each other
//                            along it (the first one to warp removes the cut between them)
//   ordered-warping          (ordered rows) no vertex warps along an edge whose other end
//                            warps. With the BCC labels this excludes every warp toward a
//                            vertex labelled 0: that vertex either warped (forbidden) or was
//                            exactly zero, and an edge with a zero end carries no cut.
//   quadruple-zero-excluded  (single-sided rows) BCC tetrahedra with four 0 vertices are not
//                            output; double-sided rows count all their placements
//   midpoint-convention      α_short = 0.5: a cut at a red edge's midpoint violates the odd
//                            end only, so no red cut survives (no BCC tetrahedron keeps a red
//                            edge labelled +/−) and the odd end's red asterisk halves are closed
// The warping facts among them (where a warped vertex can lie, where a cut survives, the
// midpoint convention, the ordered-warping exclusion) are not stated here: they are the
// answers of the mesher's own stuffing::WarpingRule (warping_rule.hpp), built by
// warping_rule(row); switching ordered-warping or midpoint-convention off asks a rule
// without them.
#pragma once
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "cases/placement.hpp"
#include "meshers/stuffing/stencil_table.hpp"
#include "meshers/stuffing/warping_rule.hpp"

namespace certimesh::cases {

enum Rule : uint32_t {
  kSignedVerticesFixed = 1u << 0,
  kCutCentralPart = 1u << 1,
  kNoCutBesideWarped = 1u << 2,
  kNoMutualWarp = 1u << 3,
  kOrderedWarping = 1u << 4,
  kQuadrupleZeroExcluded = 1u << 5,
  kMidpointConvention = 1u << 6,
  kAllRules = 0x7F,
};
const char* rule_name(Rule r);
std::vector<Rule> all_rules();

struct RowSpec {
  double alpha_long = 0, alpha_short = 0;  // exactly the doubles the mesher compares with
  bool ordered_warping = false;
  bool double_sided = false;
  uint32_t rules = kAllRules;  // rules in force (ordered-warping and quadruple-zero-excluded
                               // apply only where the row calls for them)
  stuffing::WarpingConventions warping;  // the mesher's (the thesis's); others are test mutations
};

// The warping rule the row's mesher runs (its α, ordering and conventions), as the
// enumerator applies it: without the rule midpoint-convention a cut at a red edge's
// midpoint violates neither end; without ordered-warping an ordered warp may aim at a point
// that warps.
stuffing::WarpingRule warping_rule(const RowSpec& row);

// One line of the asterisk of lattice point P, along ±kDirections[d], as placements of a
// vertex labelled 0 (parameter s of X = P + s·D): P itself (s = 0, an exact zero) and every
// point the rule lets it land on. `plus`: the half toward P + D, [0, α) (or [0, α] where a
// cut at α violates P); `minus`: the half toward P − D, its mirror (−α, 0]; `whole`: both.
struct AsteriskLine {
  Placement plus, minus, whole;
};
AsteriskLine asterisk_line(const stuffing::WarpingRule& rule, const Vec3i& P, int d);

// The spec of row `row` (1..13) of Table 3.1: its α, ordering and sidedness.
RowSpec row_spec(int row);

struct TetCase {
  int orientation = 0;
  int pattern = 0;
  int tet = 0;                      // index in the stencil entry; −1: quadruple-zero BCC tetrahedron
  std::array<Placement, 4> v;       // in the stencil tetrahedron's (positive) vertex order
  uint8_t surface_faces = 0;        // faces that can be exposed (kTetFaces order)
  int8_t graded_class = -1;         // ≥ 0: a graded background tetrahedron (graded_cases.hpp),
                                    // orientation/pattern/tet unused
  std::string class_tag;            // non-empty: a whole background class of a scheme
                                    // (cases/scheme.hpp), its tag; orientation/pattern/tet unused
  std::string id() const;           // "o3.p58.t1:+,cut(0-2),0:r2,0:x-" — unique per case
};

struct Enumeration {
  std::vector<TetCase> cases;
  // Counts of cases per stencil class (counts of +, 0, − labels, e.g. "2+1z1-") and, for
  // each rule, how many cases it removed: enumerating without that rule gives `removed`
  // more (or fewer) cases.
  std::map<std::string, int64_t> per_class;
  std::map<std::string, int64_t> removed_by_rule;
  std::string fingerprint() const;  // hex FNV-1a of the per-class counts and case ids
};

// Every case for the row. `count_rules` also fills removed_by_rule (re-enumerates once per rule).
Enumeration enumerate_cases(const stuffing::StencilTable& table, const RowSpec& row, bool count_rules = true);

// The placements of a lone BCC tetrahedron of orientation o with all four vertices
// possibly warped (0-labelled), for the safety check. Same rules.
std::vector<std::array<Placement, 4>> warped_bcc_placements(int orientation, const RowSpec& row);

}  // namespace certimesh::cases
