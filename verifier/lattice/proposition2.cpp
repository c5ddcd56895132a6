#include "verifier/lattice/proposition2.hpp"

namespace certimesh::verifier::lattice {

namespace lat = certimesh::lattice;

std::string point_str(const std::array<i128, 3>& num, i128 den, int unit) {
  std::string s = "(";
  for (int i = 0; i < 3; ++i) {
    // 2^unit · num/den, reduced.
    const Ratio r = unit >= 0 ? Ratio::make(num[i] << unit, den) : Ratio::make(num[i], den << (-unit));
    s += (r.den == 1 ? std::to_string((long long)r.num) : std::to_string((long long)r.num) + "/" + std::to_string((long long)r.den));
    s += i < 2 ? ", " : ")";
  }
  return s;
}
std::string point_str(const Vec3i& p, int unit) { return point_str({p.x, p.y, p.z}, 1, unit); }

Ratio covering_radius2_on_grid(const lat::Lattice& L, int unit) { return lat::covering_radius(L, unit).r2; }

LatticeConstants lattice_constants(const lat::Lattice& L) {
  const int unit = lat::finest_unit(L);
  LatticeConstants c;
  c.lattice = L;
  c.e2 = lat::absolute2(Ratio{lat::min_distance2(L, unit), 1}, unit);
  const auto cr = lat::covering_radius(L, unit);
  c.r2 = lat::absolute2(cr.r2, unit);
  c.voronoi_vertex = point_str(cr.centre_num, cr.centre_den, unit);
  c.voronoi_candidates = cr.voronoi_vertices_checked;
  return c;
}

}  // namespace certimesh::verifier::lattice
