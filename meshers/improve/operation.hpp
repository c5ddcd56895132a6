// A proposed topological change: the tets it removes (each named by slot and generation,
// so a proposal made on an older state of the complex is recognized as stale), the tets
// that replace them, and the qualities that justify it. Proposals are computed in parallel
// on a frozen complex and committed one by one in a fixed order (improver.cpp).
#pragma once
#include <array>
#include <cstdint>
#include <string_view>
#include <vector>

#include "meshers/improve/tet_complex.hpp"
#include "meshers/improve/tet_quality.hpp"

namespace certimesh::improve {

enum class OpKind : int {
  Smoothing,            // a vertex moved (not a replace())
  Flip23,               // a face between two tets → three tets around a new edge
  Flip32,               // an interior edge with three tets → two
  Flip44,               // an interior edge with four tets → four others
  EdgeRemoval,          // an interior edge with five or more tets (Shewchuk's ring triangulation)
  BoundaryFlip22,       // a boundary edge with two tets: the surface's 2-2 flip
  BoundaryEdgeRemoval,  // a boundary edge with three or more tets
  MultiFaceRemoval,     // faces sandwiched between two vertices → a new edge between them
  Insertion,            // a new vertex in a cavity
  Contraction,          // an edge collapsed to a point
  FlipWithMove,         // a flip and the move of one interior vertex, as one change (flip_with_move.hpp)
};
inline constexpr int kOpKinds = 11;
std::string_view op_name(OpKind k);

// In new_tets, a vertex that does not exist yet (insertion).
inline constexpr int32_t kNewVertex = -2;

struct Operation {
  OpKind kind = OpKind::Flip23;
  std::vector<int32_t> old_tets;
  std::vector<uint32_t> old_gens;
  std::vector<Tet> new_tets;
  bool boundary_changes = false;
  double old_worst = 0, new_worst = 0;  // worst quality of old_tets / new_tets (radians)
  double volume_change = 0;             // of the whole mesh
  // Insertion: the new vertex's position and side. Contraction, FlipWithMove: `moved` goes
  // to `point`.
  Vec3d point{0, 0, 0};
  bool new_vertex_on_boundary = false;
  int32_t moved = kNone;
};

// What every proposal is measured against.
struct OpSettings {
  double bias = kDefaultBias;
  AngleBounds limits = kNoBounds;  // every new tet must be admissible
  double min_gain = 1e-9;   // the worst quality must rise by more than this (radians)
  int max_ring = 10;        // edge removal: the largest ring tried
  // Operations that change boundary triangles (boundary flips) only where the surface is
  // nearly flat: the normals of the old and new boundary triangles within this angle.
  double max_surface_bend_deg = 20;
  bool change_boundary = true;  // false: boundary triangles stay (no boundary flips)
};

// Which faces of each new tet (bit i: the face opposite corner i) will be boundary faces
// when new_tets replace old_tets: those no other new tet shares and that are not an outer
// face of the cavity with a tet behind it.
std::vector<unsigned> new_boundary_masks(const TetComplex& c, const std::vector<int32_t>& old_tets, const std::vector<Tet>& new_tets);

// Records the current generations of op.old_tets.
void stamp(const TetComplex& c, Operation& op);
// Every old tet still alive with the generation it had when the op was proposed.
bool still_valid(const TetComplex& c, const Operation& op);
// Applies op (insertion: adds the vertex; contraction, flip with move: moves `moved` first). False, with
// nothing changed, if the faces do not match (TetComplex::replace).
bool commit(TetComplex& c, const Operation& op, std::vector<int32_t>* created);

}  // namespace certimesh::improve
