// Test support for the improvement suites: small meshes with known structure (a BCC block,
// a perturbed Kuhn cube grid, a ring of tets around one edge) and the checks every
// improved mesh must pass.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <random>
#include <vector>

#include "geometry/bcc_lattice.hpp"
#include "geometry/exact_orientation.hpp"
#include "geometry/tet_measures.hpp"
#include "mesh/mesh_topology.hpp"
#include "mesh/tet_mesh.hpp"
#include "support_cube_grid_mesh.hpp"

namespace certimesh::test_support {

// The BCC tetrahedra (all congruent: dihedral angles 60° ×4 and 90° ×2) whose vertices lie
// in the doubled-coordinate box [0, 2n]³, world = (h/2)·(i, j, k).
inline TetMesh bcc_block(int n, double h = 1.0) {
  TetMesh m;
  std::map<std::array<int64_t, 3>, int32_t> index;
  const auto id = [&](const Vec3i& p) {
    const auto [it, fresh] = index.try_emplace({p.x, p.y, p.z}, int32_t(m.vertices.size()));
    if (fresh) m.vertices.push_back({0.5 * h * double(p.x), 0.5 * h * double(p.y), 0.5 * h * double(p.z)});
    return it->second;
  };
  const auto inside = [&](const Vec3i& p) { return p.x >= 0 && p.y >= 0 && p.z >= 0 && p.x <= 2 * n && p.y <= 2 * n && p.z <= 2 * n; };
  constexpr auto orientations = bcc::make_orientations();
  for (int64_t i = -2; i <= 2 * n; i += 2)
    for (int64_t j = -2; j <= 2 * n; j += 2)
      for (int64_t k = -2; k <= 2 * n; k += 2)
        for (const auto& o : orientations) {
          std::array<Vec3i, 4> p;
          bool ok = true;
          for (int v = 0; v < 4; ++v) {
            p[size_t(v)] = Vec3i{i, j, k} + o.offset[size_t(v)];
            ok = ok && inside(p[size_t(v)]);
          }
          if (!ok) continue;
          std::array<int32_t, 4> t{id(p[0]), id(p[1]), id(p[2]), id(p[3])};
          const auto& v = m.vertices;
          if (orient6(v[size_t(t[0])], v[size_t(t[1])], v[size_t(t[2])], v[size_t(t[3])]) < 0) std::swap(t[2], t[3]);
          m.tets.push_back(t);
        }
  m.boundary = boundary_faces(m);
  return m;
}

// A Kuhn cube grid (support_cube_grid_mesh.hpp) with its interior vertices moved at random
// by up to `amplitude`·h per coordinate; a move that would invert a tet is halved until it
// does not. Deterministic for a seed.
inline TetMesh perturbed_grid(int n, double amplitude, unsigned seed) {
  TetMesh m = cube_grid_mesh(n, n, n, 1.0);
  std::vector<std::vector<int32_t>> tets_of(m.vertices.size());
  for (size_t t = 0; t < m.tets.size(); ++t)
    for (int32_t v : m.tets[t]) tets_of[size_t(v)].push_back(int32_t(t));
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-amplitude, amplitude);
  for (size_t v = 0; v < m.vertices.size(); ++v) {
    const Vec3d p = m.vertices[v];
    if (p.x == 0 || p.y == 0 || p.z == 0 || p.x == n || p.y == n || p.z == n) continue;
    Vec3d d{u(rng), u(rng), u(rng)};
    for (int tries = 0; tries < 20; ++tries, d = 0.5 * d) {
      m.vertices[v] = p + d;
      bool ok = true;
      for (int32_t t : tets_of[v]) {
        const auto& T = m.tets[size_t(t)];
        ok = ok && orient3d_sign(m.vertices[size_t(T[0])], m.vertices[size_t(T[1])], m.vertices[size_t(T[2])], m.vertices[size_t(T[3])]) > 0;
      }
      if (ok) break;
      m.vertices[v] = p;
    }
  }
  return m;
}

// m tets around the edge a = (0,0,h), b = (0,0,−h) with ring vertices on the unit circle
// (radius r, starting angle phase), positively oriented; the boundary is the ring's outside.
inline TetMesh edge_ring_mesh(int m, double r = 1.0, double h = 1.0, double phase = 0.0) {
  TetMesh out;
  out.vertices.push_back({0, 0, h});
  out.vertices.push_back({0, 0, -h});
  for (int i = 0; i < m; ++i) {
    const double a = phase + 2 * kPi * i / m;
    out.vertices.push_back({r * std::cos(a), r * std::sin(a), 0});
  }
  for (int i = 0; i < m; ++i) {
    std::array<int32_t, 4> t{0, 1, 2 + i, 2 + (i + 1) % m};
    const auto& v = out.vertices;
    if (orient6(v[size_t(t[0])], v[size_t(t[1])], v[size_t(t[2])], v[size_t(t[3])]) < 0) std::swap(t[2], t[3]);
    out.tets.push_back(t);
  }
  out.boundary = boundary_faces(out);
  return out;
}

// The same tets (as vertex position quadruples, sorted), whatever their order and numbering.
inline std::vector<std::array<double, 12>> tet_geometry(const TetMesh& m) {
  std::vector<std::array<double, 12>> out;
  for (const auto& t : m.tets) {
    std::array<std::array<double, 3>, 4> c;
    for (int i = 0; i < 4; ++i) {
      const Vec3d& p = m.vertices[size_t(t[size_t(i)])];
      c[size_t(i)] = {p.x, p.y, p.z};
    }
    std::sort(c.begin(), c.end());
    std::array<double, 12> flat;
    for (int i = 0; i < 12; ++i) flat[size_t(i)] = c[size_t(i / 3)][size_t(i % 3)];
    out.push_back(flat);
  }
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace certimesh::test_support
