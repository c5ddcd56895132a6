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
// What neither version can express: stencil tables for non-BCC classes (a surface-graded
// scheme's cut part). parse_scheme rejects such input with a clear message.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "cases/enumerator.hpp"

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

struct WholeClass {
  std::string tag;   // unique within the scheme; the prefix of its case ids ("hp0:...")
  std::string kind;  // descriptive ("half-pyramid", "bisected", ...)
  int level = 0;     // descriptive: 0 leaf level, 1 standing for every coarser level
  std::array<Vec3i, 4> v{};                    // positively oriented
  std::array<std::vector<Warp>, 4> warps;      // in file order
  int protected_mask = 0;                      // vertex bits of the protected face (0: none)
  int diagonal_mask = 0;                       // vertex bits of the diagonal (0: none)
  // The lcm of the warps' scale denominators: the factor the enumerator scales the class by.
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
  int format = 1;  // 1 or 2 (cases/scheme.hpp's header); scheme_json writes the lowest that fits
  std::string name, description;
  bool has_stuffed = true;             // version 1: the BCC Parity-Rule table
  uint32_t stuffed_rules = kAllRules;  // enumerator rules in force for the stuffed part
  std::vector<WholeClass> whole;
  std::vector<SchemeVariant> variants;  // ≥ 1; the first is the scheme's headline result
  std::vector<int> rows;                // Table 3.1 rows proven by default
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
// removed_by_rule counts what flipping each rule changes.
Enumeration enumerate_whole_cases(const Scheme& s, const RowSpec& row, const WholeRules& rules);

}  // namespace certimesh::cases
