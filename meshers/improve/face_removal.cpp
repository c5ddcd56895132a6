#include "meshers/improve/face_removal.hpp"

#include <cmath>

#include "geometry/tet_measures.hpp"

namespace certimesh::improve {

bool propose_flip23(const TetComplex& c, int32_t t, int i, const OpSettings& s, Operation& op) {
  const int32_t n = c.neighbor(t, i);
  if (n == kNone) return false;
  const Tet& T = c.tet(t);
  const Tet& N = c.tet(n);
  const int32_t d = T[size_t(i)];
  int32_t e = kNone;
  for (int32_t w : N)
    if (w != T[0] && w != T[1] && w != T[2] && w != T[3]) e = w;
  // The face as t lists it (counter-clockwise seen from e's side): (d, e, x, y) is then
  // positively oriented for each consecutive pair.
  const auto& f = kTetFaces[size_t(i)];
  const int32_t x[3] = {T[size_t(f[0])], T[size_t(f[1])], T[size_t(f[2])]};
  const double old_worst = std::min(tet_quality(c.corners(t), s.bias), tet_quality(c.corners(n), s.bias));
  const double threshold = old_worst + s.min_gain;
  const Vec3d pd = c.position(d), pe = c.position(e);
  std::array<Tet, 3> tets;
  double worst = INFINITY;
  for (int k = 0; k < 3; ++k) {
    const int32_t p = x[k], q = x[(k + 1) % 3], r = x[(k + 2) % 3];
    const std::array<Vec3d, 4> pts{pd, pe, c.position(p), c.position(q)};
    const double quality = tet_quality(pts, s.bias);
    if (!(quality > threshold)) return false;
    // Face (e, p, q) was n's face opposite r; face (d, p, q) was t's face opposite r.
    const unsigned mask = (c.boundary_face(n, c.local_index(n, r)) ? 1u : 0u) | (c.boundary_face(t, c.local_index(t, r)) ? 2u : 0u);
    if (!admissible(pts, mask, s.limits)) return false;
    tets[size_t(k)] = {d, e, p, q};
    worst = std::min(worst, quality);
  }
  op = Operation{};
  op.kind = OpKind::Flip23;
  op.old_tets = {t, n};
  stamp(c, op);
  op.new_tets.assign(tets.begin(), tets.end());
  op.old_worst = old_worst;
  op.new_worst = worst;
  return true;
}

}  // namespace certimesh::improve
