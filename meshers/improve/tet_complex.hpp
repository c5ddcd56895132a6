// TetComplex: the mutable tetrahedral mesh the improver works on — vertex positions, tets
// with their four face neighbours, one incident tet per vertex, and the boundary implied by
// the faces without a neighbour. Every topological operation (flips, edge removal,
// insertion, contraction) is one call of replace(): a set of tets out, a set of tets in,
// with the cavity's outer faces matched by vertex triple. Freed slots are reused last-in,
// first-out, so the slot numbering — and with it the output — is a function of the
// sequence of operations alone.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "geometry/vec3.hpp"
#include "mesh/tet_mesh.hpp"

namespace certimesh::improve {

using Tet = std::array<int32_t, 4>;
inline constexpr int32_t kNone = -1;

// The edge ab seen from its tets: ring vertices u_0, u_1, ... such that (a, b, u_i, u_{i+1})
// is a positively oriented tet (the tet tets[i]). A closed ring (interior edge) has as many
// vertices as tets; an open ring (boundary edge) one more, u_0 and u_m on the two boundary
// faces (a, b, u_0) and (a, b, u_m).
struct EdgeRing {
  int32_t a = kNone, b = kNone;
  std::vector<int32_t> tets;
  std::vector<int32_t> ring;
  bool closed = false;
};

class TetComplex {
 public:
  // Builds the face adjacency of `mesh`. Throws InputError("<where>: ...") if a face has
  // more than two tets, two tets on a face agree in orientation, a tet is degenerate or
  // not positively oriented (exact predicate), or an index is out of range.
  static TetComplex from_mesh(const TetMesh& mesh, const std::string& where);
  // Live tets in slot order, live vertices in index order (vertices a contraction removed
  // are dropped, others renumbered in order), the boundary from the faces without a
  // neighbour, outward oriented.
  TetMesh to_mesh() const;

  int32_t num_slots() const { return int32_t(tv_.size()); }
  int32_t num_vertices() const { return int32_t(pos_.size()); }
  int64_t num_tets() const { return live_tets_; }
  bool alive(int32_t t) const { return tv_[size_t(t)][0] != kNone; }
  const Tet& tet(int32_t t) const { return tv_[size_t(t)]; }
  // The tet across the face opposite local vertex i, or kNone on the boundary.
  int32_t neighbor(int32_t t, int i) const { return tn_[size_t(t)][size_t(i)]; }
  // Changes whenever slot t is freed or filled: (t, generation) names one tet for ever.
  uint32_t generation(int32_t t) const { return gen_[size_t(t)]; }
  const Vec3d& position(int32_t v) const { return pos_[size_t(v)]; }
  void set_position(int32_t v, const Vec3d& p) { pos_[size_t(v)] = p; }
  const std::vector<Vec3d>& positions() const { return pos_; }
  bool on_boundary(int32_t v) const { return boundary_[size_t(v)] != 0; }
  bool vertex_alive(int32_t v) const { return vtet_[size_t(v)] != kNone; }
  // Some live tet containing v (kNone for a vertex no tet uses).
  int32_t tet_of(int32_t v) const { return vtet_[size_t(v)]; }
  // The corner positions of tet t.
  std::array<Vec3d, 4> corners(int32_t t) const;
  // Local index of v in t, or −1.
  int local_index(int32_t t, int32_t v) const;
  // True if face i of tet t has no neighbour.
  bool boundary_face(int32_t t, int i) const { return tn_[size_t(t)][size_t(i)] == kNone; }

  // The tets containing v (appended to `out` after clearing it), by a walk over faces.
  void star(int32_t v, std::vector<int32_t>& out) const;
  // The vertices sharing a tet with v (sorted, without v).
  void neighbors(int32_t v, std::vector<int32_t>& out) const;
  // A live tet containing both a and b, or kNone.
  int32_t tet_with_edge(int32_t a, int32_t b) const;
  // The ring of edge ab starting from tet t (which must contain a and b). Returns false if
  // the edge is a non-manifold boundary edge (its tets form more than one fan).
  bool edge_ring(int32_t a, int32_t b, int32_t t, EdgeRing& out) const;

  // Replaces `old_tets` (live, distinct) by `new_tets` (positively oriented by their
  // caller's exact test). The faces of the cavity's outside must be matched one to one by
  // faces of new tets, with the outside neighbours re-linked; new faces no other new tet
  // shares become boundary faces. Unless `boundary_may_change`, the boundary must stay the
  // same faces. Returns false (and changes nothing) if the faces do not match. The slots
  // of the new tets are appended to `created` when it is given.
  bool replace(std::span<const int32_t> old_tets, std::span<const Tet> new_tets, bool boundary_may_change,
               std::vector<int32_t>* created = nullptr);
  // A new vertex (no tet yet: give it tets with replace()); returns its index.
  int32_t add_vertex(const Vec3d& p, bool on_boundary);
  // Marks v as on or off the boundary (the caller keeps it consistent with the faces).
  void set_on_boundary(int32_t v, bool b) { boundary_[size_t(v)] = b ? 1 : 0; }

  // Empty when the structure is consistent (neighbours symmetric and sharing their face,
  // vertex tets live and incident, boundary flags agreeing with the boundary faces);
  // otherwise what is wrong first. For tests and debugging: linear time.
  std::string check() const;

 private:
  int32_t allocate();
  void release(int32_t t);

  std::vector<Vec3d> pos_;
  std::vector<uint8_t> boundary_;
  std::vector<int32_t> vtet_;
  std::vector<Tet> tv_;
  std::vector<Tet> tn_;
  std::vector<uint32_t> gen_;
  std::vector<int32_t> free_;
  int64_t live_tets_ = 0;
};

// The local indices (c, d) of the two vertices of t other than local ia and ib, ordered so
// that (ia, ib, c, d) is an even permutation of (0, 1, 2, 3): then (a, b, t[c], t[d]) has
// the orientation of t.
std::array<int, 2> other_two_even(int ia, int ib);

}  // namespace certimesh::improve
