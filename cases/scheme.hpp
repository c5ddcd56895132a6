// A cut-and-warp scheme (issue 17): everything the angle proof of an isosurface-stuffing
// mesher needs to know about its background grid, read from a JSON file in cases/schemes/.
//
// A scheme has
//   * a stuffed part: the background tetrahedra that can meet the isosurface, cut and warped
//     and triangulated by a stencil table. Format version 1 knows one: the BCC lattice with
//     the meshers' own Parity-Rule table (stuffing::StencilTable::standard()), enumerated by
//     enumerate_cases under the named rules of cases/enumerator.hpp, each a switch;
//   * whole classes: congruence classes of background tetrahedra that never meet the
//     isosurface and are output whole when one vertex is positive (the interior-graded
//     grid's half-pyramids, bisected, quadrisected and coarse BCC tetrahedra). Each has exact
//     integer vertices (leaf-lattice doubled coordinates, positively oriented), and per
//     vertex the directions it may warp along — leaf-lattice edge directions, whose colour
//     is the edge class that gives the warp its α (black: α_long, red: α_short). A warped
//     vertex lands where stuffing::WarpingRule::landing says (asterisk_line's `plus` half);
//   * the whole-class rules, as switches, in one or more named variants:
//       extra-octants               the class's protected face never has all 3 vertices warped
//       diagonal-octants            the class's diagonal never has both ends warped
//       red-target-neighbours-warp  (ordered warping, α_short = ½) a vertex that is a red
//                                   neighbour of another vertex's warp target is warped
//     (what each rule stands on is stated where the mesher guarantees it:
//     cases/graded_cases.hpp for the interior-graded grid);
//   * the α rows it is proven for by default (Table 3.1's rows).
//
// File format (every key required unless marked optional):
//   {"format": "certimesh-scheme/1", "name": "...", "description": "...",
//    "rows": "table-3.1" | [1, 3, ...],
//    "grid": "red-green" | "kuhn" (optional; absent: red-green),
//    "stuffed": {"grid": "bcc", "stencils": "parity-rule", "rules": ["signed-vertices-fixed", ...]}
//               | null,
//    "whole_classes": [{"tag": "hp0", "kind": "half-pyramid", "level": 0,
//                       "vertices": [[x,y,z] ×4],
//                       "warp_directions": [[WARP, ...] ×4],
//                       "protected_face": [i,j,k] (optional), "diagonal": [i,j] (optional)}, ...],
//    "variants": [{"name": "thesis", "extra-octants": true, "diagonal-octants": false,
//                  "red-target-neighbours-warp": true}, ...]}
// WARP is either [dx,dy,dz], a leaf-lattice edge direction (its colour gives the α; its far
// end's parity the midpoint convention), or {"d": [dx,dy,dz], "class": "black"|"red",
// "odd_end": bool} for any other grid edge from the vertex (a longer edge of a larger
// neighbour, a blue diagonal): the vertex lands at a fraction of the whole vector d that
// the rule gives for that α class, odd_end saying whether the vertex is the end the
// midpoint convention gives the cut to. A warp never aims at another vertex of its class (a
// kept tetrahedron has no negative vertex).
// Format version 2 ("certimesh-scheme/2") is version 1 plus an α per edge end: a warp object
// may carry "alpha_scale": [p, q] (integers, 1 ≤ p ≤ q ≤ 8): the vertex's violation
// threshold on that edge is (p/q)·α of the edge's class instead of α — an asymmetric α when
// the edge's other end keeps its own (e.g. the fine end of a coarse transition edge warping
// only as far as its own level's α allows). Exactly: the vertex lands at P + s·(p/q)·D,
// s ∈ [0, α]; the enumerator scales the class by the lcm of its q's (angles are
// scale-invariant), so such cases' coordinates are the file's times that lcm. A scaled warp
// is never a leaf-lattice asterisk line (its landing comes from WarpingRule::landing of its
// class), and a class with one cannot be under red-target-neighbours-warp (parse_scheme
// rejects it). Version 1 files read exactly as before.
// Format version 3 ("certimesh-scheme/3") is version 2 plus the CUT part of a class — what
// a surface-graded mesher does with a background tetrahedron of the class that the
// isosurface crosses. A class may carry, both or neither (neither: it is only ever output
// whole, as in versions 1 and 2):
//   "edges": [EDGE ×6], its six tetrahedron edges in bcc::kTetEdgeVertices order
//            ((0,1), (0,2), (0,3), (1,2), (1,3), (2,3)), each
//            {"class": "black"|"red", "alpha_scale": [[p0, q0], [p1, q1]]}: the edge's α class
//            and each end's violation threshold on it, (p0/q0)·α at the edge's first vertex
//            and (p1/q1)·α at its second (1 ≤ p ≤ q ≤ 8; [1, 1]: the whole α). For the
//            mesher this is the warp limit on the class's own edges: a cut at fraction t from
//            end i violates end i iff t < (p_i/q_i)·α, so a cut survives on [(p0/q0)α, 1 − (p1/q1)α]
//            and a violated end lands within (p_i/q_i)·α of the edge, as for "warp_directions".
//            Optional "clamp": true (a clamped edge): a cut at t ∈ [(p_i/q_i)·α, α) from end i
//            does not violate i (i does not warp: its warp stays within its local size) but
//            is moved along the edge to t = α, so every surviving cut lies on [α, 1 − α] as on
//            a uniform BCC edge; the cost is a surface vertex up to (1 − p_i/q_i)·α of the
//            edge off the isosurface;
//   "stencils": one entry per sign pattern with at least one + and one − vertex (all 50;
//            parse_scheme requires each), {"signs": "+0-+" (vertex 0's label first),
//            "triangulations": [[[r, r, r, r], ...], ...]}: the kept region of the class
//            under that labelling — the hull of its + and 0 vertices and of the cut points of
//            its +/− edges — as one or more alternative triangulations, each a list of
//            positively oriented output tetrahedra whose refs are stuffing::StencilTable's
//            (0..3 the class's vertices, 4..9 the cut point on tetrahedron edge ref − 4).
//            EVERY listed triangulation is proven: the mesher may output any one of them,
//            and must choose, on each class face labelled (+, +, −), the same diagonal as the
//            tetrahedron across it (cases/class_stencils.hpp: the scheme's diagonal rule and
//            where it leaves the tie-break to the mesher). parse_scheme checks every
//            triangulation exactly (cases/class_stencils.hpp: orientation, faces, volume).
// What a format 3 class means for a mesher (stuff --graded-surface reads the same file):
//   * which background tetrahedra it stands for: every tetrahedron of the grid congruent to
//     its "vertices" together with its vertices' grid stars — congruent by a translation, one
//     of the 48 signed axis permutations and a vertex order (cases/surface_patches.cpp,
//     class_key): the mesher maps its tetrahedron onto the class by that congruence and maps
//     vertex k of the class to its own vertex; cut ref 4 + e is then the cut point on the
//     edge between the images of kTetEdgeVertices[e] (under a reflection the listed
//     tetrahedra come out negatively oriented: swap two vertices);
//   * its warp limit: a vertex of the class violated by a cut at fraction t of an edge
//     warps only if t < (p/q)·α on that edge ("warp_directions" for the edges leaving the
//     class, "edges" for its own); both ends of an edge see the same cut, each with its own
//     threshold; with "clamp" a non-violating cut closer than α to an end is moved to α;
//   * its stencils: for the labels after warping, output one of the listed triangulations,
//     the one whose diagonals on the class's (+, +, −) faces agree with the neighbours'
//     (every listed one is proven; cases/class_stencils.hpp says which faces are the
//     mesher's to break ties on; every tie-break by a global vertex order — e.g. the
//     lexicographic order of lattice points — has a triangulation, though on a prism with
//     three tie faces the two cyclic combinations, which no order gives, may not);
//   * labels with no − vertex: the class whole, as in versions 1 and 2.
// The cut cases of such a class (enumerate_whole_cases): each cut pattern, each listed
// triangulation, each output tetrahedron; + vertices fixed, − vertices not output, each cut
// point anywhere on its surviving range, each 0 vertex at its lattice point or warped along
// any of its "warp_directions" or along a class edge toward a − vertex (that edge's
// threshold at it) — and, where the row's warping lets a warp aim at a point that warps
// later (unordered warping), toward another 0 vertex; the whole cases of a cut class get
// those edge warps too. A pattern with four 0 vertices is never cut; tetrahedra with only + and
// 0 labels are the class's whole cases, as before.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "cases/class_stencils.hpp"
#include "cases/enumerator.hpp"
#include "meshers/stuffing/grid_family.hpp"

namespace certimesh::cases {

// One direction a whole-class vertex may warp along.
struct Warp {
  Vec3i D{};                                 // the whole grid edge, from the vertex
  bcc::EdgeColor color = bcc::EdgeColor::Black;  // whose α
  bool odd_end = false;                      // the midpoint convention's end
  int leaf_direction = -1;                   // ≥ 0: D is bcc::kDirections[leaf_direction]
  int scale_num = 1, scale_den = 1;          // format 2: the threshold is (num/den)·α
  bool scaled() const { return scale_num != scale_den; }
  friend bool operator==(const Warp&, const Warp&) = default;
};

// Format 3: one tetrahedron edge of a cut class (kTetEdgeVertices order).
struct CutEdge {
  bcc::EdgeColor color = bcc::EdgeColor::Black;  // whose α
  std::array<int, 2> num{1, 1}, den{1, 1};       // threshold (num/den)·α at the edge's first, second vertex
  bool clamp = false;                            // cuts survive on [α, 1 − α] whatever the thresholds
  friend bool operator==(const CutEdge&, const CutEdge&) = default;
};

// Format 3: where a cut on a class edge survives — the prover's cut point range and the
// mesher's clamp, one rule: with m = lcm(den0, den1), a cut at fraction t from the edge's
// first vertex lies on [(lo/m)·α, 1 − (hi/m)·α] (lo = m·num0/den0, or m on a clamped edge;
// hi likewise at the second vertex).
struct CutRange {
  int m = 1, lo = 1, hi = 1;
  double lo_fraction(double alpha) const { return alpha * lo / m; }
  double hi_fraction(double alpha) const { return 1 - alpha * hi / m; }
};
CutRange cut_range(const CutEdge& e);
// The mesher's clamp on a cut that violates neither end (t from the edge's first vertex, α
// of the edge's class): moved into cut_range's interval (a no-op on an unclamped edge, whose
// surviving cuts are in it already).
double clamp_cut(const CutEdge& e, double t, double alpha);

// Format 3: the stencil of one cut sign pattern of a class.
struct ClassStencil {
  int pattern = 0;                          // stuffing::pattern_of order of signs
  std::vector<StencilTets> triangulations;  // alternatives, every one proven
};

struct WholeClass {
  std::string tag;   // unique within the scheme; the prefix of its case ids ("hp0:...")
  std::string kind;  // descriptive ("half-pyramid", "bisected", ...)
  int level = 0;     // descriptive: 0 leaf level, 1 standing for every coarser level
  std::array<Vec3i, 4> v{};                    // positively oriented
  std::array<std::vector<Warp>, 4> warps;      // in file order
  int protected_mask = 0;                      // vertex bits of the protected face (0: none)
  int diagonal_mask = 0;                       // vertex bits of the diagonal (0: none)
  bool cut = false;                            // format 3: the class has a cut part
  std::array<CutEdge, 6> edges{};              // with cut: its edges' α classes and end thresholds
  std::vector<ClassStencil> stencils;          // with cut: one per cut pattern, by pattern
  // The lcm of the warps' (and cut edges') scale denominators: the factor the enumerator
  // scales the class by.
  int scale() const;
};

struct WholeRules {
  bool extra_octants = true;
  bool diagonal_octants = false;
  bool red_target_neighbours_warp = true;
};

struct SchemeVariant {
  std::string name;
  WholeRules rules;
};

struct Scheme {
  int format = 1;  // 1, 2 or 3 (cases/scheme.hpp's header); scheme_json writes the lowest that fits
  std::string name, description;
  bool has_stuffed = true;             // version 1: the BCC Parity-Rule table
  uint32_t stuffed_rules = kAllRules;  // enumerator rules in force for the stuffed part
  std::vector<WholeClass> whole;
  std::vector<SchemeVariant> variants;  // ≥ 1; the first is the scheme's headline result
  std::vector<int> rows;                // Table 3.1 rows proven by default
  // The surface-graded mesher's grid family the classes are of ("grid"; the witnesses'
  // realization builds it, verifier/scheme_witness.hpp). Absent: red-green, the family of
  // every scheme before it was recorded (the octree schemes have no mesher grid).
  stuffing::GridFamily grid = stuffing::GridFamily::RedGreen;
};

// Parses and validates a scheme; throws InputError("WHERE: ...") on any problem (unknown
// keys or rules, non-integer or degenerate or negatively oriented vertices, a warp
// direction that is not a leaf-lattice edge, duplicate tags, no variant).
Scheme parse_scheme(const std::string& json_text, const std::string& where);
Scheme read_scheme(const std::string& path);

// The row's spec with the scheme's stuffed rules.
RowSpec scheme_row_spec(const Scheme& s, int row);

// Where a vertex at P lands when it warps along w: the segment P + s·D, s from 0 (P itself,
// an exact zero) to the rule's landing fraction (asterisk_line's `plus` half for an unscaled
// leaf direction). `scale`: the class's scale (WholeClass::scale()); the segment is then
// scale·P + s·(scale·num/den)·D.
Placement warp_placement(const stuffing::WarpingRule& rule, const Vec3i& P, const Warp& w, int scale = 1);

// Every case of the scheme's whole classes for `row` under `rules`: for each class, each
// set of warped vertices (not all four: a kept tetrahedron has a positive vertex) that the
// rules allow, each combination of warp directions. A face is a surface face when its three
// vertices are warped. Case ids are "TAG:placements"; per_class keys "TAG N warped";
// removed_by_rule counts what flipping each rule changes. Then, for each class with a cut
// part (format 3), its cut cases (above; the whole-class rules do not apply to them): ids
// "TAG.pPATTERN.aALT.tTET:placements" (ALT the triangulation's index in its stencil),
// per_class keys "TAG cut".
// A cut case's TetCase has class_tag, pattern, tet and orientation = ALT (≥ 0; whole cases
// have −1).
Enumeration enumerate_whole_cases(const Scheme& s, const RowSpec& row, const WholeRules& rules);

// The cut cases of one triangulation of one stencil of a cut class (for the stencil search:
// the same cases enumerate_whole_cases lists for it).
Enumeration enumerate_alternative_cases(const WholeClass& wc, const RowSpec& row, size_t stencil, size_t alt);

}  // namespace certimesh::cases
