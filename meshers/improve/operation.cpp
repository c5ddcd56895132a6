#include "meshers/improve/operation.hpp"

#include <algorithm>

namespace certimesh::improve {

std::string_view op_name(OpKind k) {
  switch (k) {
    case OpKind::Smoothing: return "smoothing";
    case OpKind::Flip23: return "flip23";
    case OpKind::Flip32: return "flip32";
    case OpKind::Flip44: return "flip44";
    case OpKind::EdgeRemoval: return "edge_removal";
    case OpKind::BoundaryFlip22: return "boundary_flip22";
    case OpKind::BoundaryEdgeRemoval: return "boundary_edge_removal";
    case OpKind::MultiFaceRemoval: return "multi_face_removal";
    case OpKind::Insertion: return "insertion";
    case OpKind::Contraction: return "contraction";
    case OpKind::FlipWithMove: return "flip_with_move";
  }
  return "?";
}

std::vector<unsigned> new_boundary_masks(const TetComplex& c, const std::vector<int32_t>& old_tets, const std::vector<Tet>& new_tets) {
  using Key = std::array<int32_t, 3>;
  const auto key = [](const Tet& t, int i) {
    Key k{};
    int n = 0;
    for (int j = 0; j < 4; ++j)
      if (j != i) k[size_t(n++)] = t[size_t(j)];
    std::sort(k.begin(), k.end());
    return k;
  };
  std::vector<int32_t> cavity = old_tets;
  std::sort(cavity.begin(), cavity.end());
  // Interior outer faces: a tet outside the cavity lies behind them.
  std::vector<Key> covered;
  for (int32_t t : old_tets)
    for (int i = 0; i < 4; ++i) {
      const int32_t n = c.neighbor(t, i);
      if (n != kNone && !std::binary_search(cavity.begin(), cavity.end(), n)) covered.push_back(key(c.tet(t), i));
    }
  std::sort(covered.begin(), covered.end());
  std::vector<Key> faces, sorted;
  for (const Tet& t : new_tets)
    for (int i = 0; i < 4; ++i) faces.push_back(key(t, i));
  sorted = faces;
  std::sort(sorted.begin(), sorted.end());
  std::vector<unsigned> masks(new_tets.size(), 0);
  for (size_t f = 0; f < faces.size(); ++f) {
    const auto range = std::equal_range(sorted.begin(), sorted.end(), faces[f]);
    const bool shared = range.second - range.first > 1;
    const bool behind = std::binary_search(covered.begin(), covered.end(), faces[f]);
    if (!shared && !behind) masks[f / 4] |= 1u << (f % 4);
  }
  return masks;
}

void stamp(const TetComplex& c, Operation& op) {
  op.old_gens.resize(op.old_tets.size());
  for (size_t i = 0; i < op.old_tets.size(); ++i) op.old_gens[i] = c.generation(op.old_tets[i]);
}

bool still_valid(const TetComplex& c, const Operation& op) {
  for (size_t i = 0; i < op.old_tets.size(); ++i)
    if (!c.alive(op.old_tets[i]) || c.generation(op.old_tets[i]) != op.old_gens[i]) return false;
  return true;
}

bool commit(TetComplex& c, const Operation& op, std::vector<int32_t>* created) {
  if (op.kind == OpKind::Insertion) {
    const int32_t v = c.add_vertex(op.point, op.new_vertex_on_boundary);
    std::vector<Tet> tets = op.new_tets;
    for (Tet& t : tets)
      for (int32_t& w : t)
        if (w == kNewVertex) w = v;
    return c.replace(op.old_tets, tets, op.boundary_changes, created);
  }
  if (op.moved != kNone) {
    const Vec3d before = c.position(op.moved);
    c.set_position(op.moved, op.point);
    if (c.replace(op.old_tets, op.new_tets, op.boundary_changes, created)) return true;
    c.set_position(op.moved, before);
    return false;
  }
  return c.replace(op.old_tets, op.new_tets, op.boundary_changes, created);
}

}  // namespace certimesh::improve
