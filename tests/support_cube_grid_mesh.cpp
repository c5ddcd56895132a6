#include "support_cube_grid_mesh.hpp"

#include <algorithm>

#include "geometry/tet_measures.hpp"
#include "mesh/mesh_topology.hpp"

namespace certimesh {

TetMesh cube_grid_mesh(int nx, int ny, int nz, double h, const std::function<bool(int, int, int)>& keep) {
  TetMesh m;
  const auto id = [&](int i, int j, int k) { return int32_t((size_t(k) * size_t(ny + 1) + size_t(j)) * size_t(nx + 1) + size_t(i)); };
  for (int k = 0; k <= nz; ++k)
    for (int j = 0; j <= ny; ++j)
      for (int i = 0; i <= nx; ++i) m.vertices.push_back({h * i, h * j, h * k});
  static constexpr int perms[6][3] = {{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}};
  for (int k = 0; k < nz; ++k)
    for (int j = 0; j < ny; ++j)
      for (int i = 0; i < nx; ++i) {
        if (keep && !keep(i, j, k)) continue;
        for (const auto& p : perms) {
          // The monotone path 000 -> 111 stepping along axes p[0], p[1], p[2].
          int c[3] = {i, j, k};
          std::array<int32_t, 4> t;
          t[0] = id(c[0], c[1], c[2]);
          for (int s = 0; s < 3; ++s) {
            ++c[p[s]];
            t[size_t(s + 1)] = id(c[0], c[1], c[2]);
          }
          const auto& v = m.vertices;
          if (orient6(v[size_t(t[0])], v[size_t(t[1])], v[size_t(t[2])], v[size_t(t[3])]) < 0) std::swap(t[2], t[3]);
          m.tets.push_back(t);
        }
      }
  m.boundary = boundary_faces(m);
  return m;
}

}  // namespace certimesh
