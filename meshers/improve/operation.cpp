#include "meshers/improve/operation.hpp"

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
  }
  return "?";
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
  if (op.kind == OpKind::Contraction) {
    const Vec3d before = c.position(op.moved);
    c.set_position(op.moved, op.point);
    if (c.replace(op.old_tets, op.new_tets, op.boundary_changes, created)) return true;
    c.set_position(op.moved, before);
    return false;
  }
  return c.replace(op.old_tets, op.new_tets, op.boundary_changes, created);
}

}  // namespace certimesh::improve
