// Lattice refinement (thesis §4.4–4.5): Delaunay refinement that inserts only points of
// the lattices SC_k = 2^k Z³ and BCC_k = 2^k (Z³ ∪ Z³+(½,½,½)) (geometry/lattices.hpp),
// producing a *superset mesh* of Ω = {f ≥ 0} (§4.2).
//
//   Algorithm 1 (no input vertices): size enforcement via Algorithm 2 (f = 0); quality
//     enforcement with the finest-label vertex v and the inner ball of radius r(L') tangent
//     at v inside the circumsphere, L' = next coarser lattice; Lemma 12's fallback; the
//     empty-half-space rule for hull faces. Every output tetrahedron: dihedral angles in
//     [30°, 135°], radius-edge ratio ≤ √5/2.
//   Algorithm 3 (input vertices with arbitrary coordinates): Algorithms 4, 5, 6, the
//     forbidden regions R(p, k) and the safety factor ρ = √3(2+√6)/4; ratio ≤ 1.368.
//
// The lattice world coordinates are exactly the lattice coordinates (SC_0 = Z³ in the
// units of Ω), so every lattice point is an exact `double` and CGAL's exact predicates see
// exactly the points the lemmas are about. Every lattice-point choice (tangent ball,
// circumsphere, empty ball, forbidden region, the level j of Algorithm 2) is decided in
// exact arithmetic (GMP rationals; comparisons with sums of square roots by MPFR
// intervals refined until they separate — never a tolerance). The quality test that
// triggers refinement is exact too (a filtered double evaluation with a GMP fallback),
// because Table 4.1 holds tetrahedra exactly at 30°, 135° and √5/2.
//
// This header is CGAL-free; CGAL is used in lattice_refinement.cpp only. The input vertices
// of Algorithm 3 are read by meshers/io/points_file.hpp.
#pragma once
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "geometry/vec3.hpp"
#include "mesh/tet_mesh.hpp"
#include "meshers/domains/cut_function.hpp"

namespace certimesh::refinement {

// s(p) = min(max_size, size + rate · d(p)), d = distance to `point` or to ∂Ω (estimated by
// |f(p)| / lipschitz, a lower bound of the distance, so the estimate only refines more).
// rate = 0: the constant sizing s ≡ size. The rate must lie in [0, 1] so that s is
// 1-Lipschitz, which makes lfs_s(v) = s(v) for v ∈ Ω (used by min_nn_over_lfs).
struct Sizing {
  enum class Source { None, Point, Boundary };
  double size = 0.1;
  double rate = 0;
  double max_size = std::numeric_limits<double>::infinity();
  Source source = Source::None;
  Vec3d point{};
};

struct RefineOptions {
  Sizing sizing;
  std::vector<Vec3d> input_vertices;  // Algorithm 3 when non-empty
  // A Lipschitz constant of f (|f(p) − f(q)| ≤ L |p − q|): tetrahedra are dropped, and
  // half-spaces / points declared outside Ω, only when f + L·radius < 0 is proven.
  // The built-in sphere, torus, box and their CSG/translate/scale combinations are 1-Lipschitz.
  double lipschitz = 1.0;  // a true bound on |∇f|; +∞ keeps every tetrahedron
  int64_t max_vertices = 5'000'000;  // safety stop (reported, not silently truncated)
  bool check_voronoi_edges = true;   // size candidates where Voronoi edges cross ∂Ω
};

enum class VertexType : int8_t { Input = -1, Size = 0, Type1 = 1, Type2 = 2, Type3 = 3, Type11 = 11, Type12 = 12 };
enum class LabelKind : int8_t { SC = 0, BCC = 1, Input = 2 };

struct VertexLabel {
  LabelKind kind = LabelKind::SC;
  int level = 0;  // k of SC_k / BCC_k (meaningless for input vertices)
  VertexType type = VertexType::Size;
};

struct RefineStats {
  int64_t input_vertices = 0;
  int64_t lattice_vertices = 0;
  int64_t insertions_size = 0;       // size enforcement (Algorithm 2 on an empty ball)
  int64_t insertions_quality = 0;    // quality enforcement (Algorithms 1, 4, 5, 6) incl. hull
  int64_t insertions_hull = 0;       // of which: empty-half-space rule
  int64_t insertions_voronoi_edge = 0;  // of which size: Voronoi edge ∩ ∂Ω candidates
  int64_t insertions_type[7] = {};   // by type: 0, 1, 2, 3, 1.1, 1.2, (unused)
  int64_t algorithm6_calls = 0;
  int64_t algorithm5_calls = 0;
  int64_t algorithm5_fallbacks = 0;  // no candidate found (not expected; falls back to Algorithm 6)
  int64_t skipped_choices = 0;       // size-enforcement choices rejected by an exact check
  int64_t quality_tests_integer = 0;  // quality tests decided in __int128 (vertices on a common dyadic grid)
  int64_t quality_tests_filter = 0;   // decided by the double filter
  int64_t exact_fallbacks = 0;        // decided in GMP rationals (neither of the above applied)
  int64_t triangulation_vertices = 0;
  int64_t triangulation_cells = 0;
  int64_t dropped_tetrahedra = 0;
  double max_radius_edge = 0;
  double max_radius_edge_all_kept = 0;
  double min_nn_over_lfs = std::numeric_limits<double>::infinity();  // over vertices in Ω
  int64_t min_nn_over_lfs_vertices = 0;
  double max_circumradius_over_sizing = 0;  // over kept tets whose circumcentre is in Ω
  int finest_level = 0, coarsest_level = 0;
  bool hit_vertex_limit = false;
  double seconds_refine = 0, seconds_total = 0;
  std::vector<std::string> notes;
};

struct RefineResult {
  TetMesh mesh;                      // kept tetrahedra (positively oriented), all their vertices, and the
                                     // boundary: facets between a kept and a dropped or infinite cell
  std::vector<VertexLabel> labels;   // per mesh vertex
  RefineStats stats;
};

// Throws InputError for bad input (size ≤ 0 or not finite, NaN coordinates, duplicate input
// vertices, a domain with no volume, rate outside [0, 1]).
RefineResult refine(const CutFunction& f, const RefineOptions& options);

// Radius-edge ratio bound and dihedral window of the algorithm that runs.
inline constexpr double kBetaLattice = 1.1180339887498949;  // √5/2
inline constexpr double kBetaInput = 1.368;

}  // namespace certimesh::refinement
