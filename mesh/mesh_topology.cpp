#include "mesh/mesh_topology.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <climits>

#include "geometry/errors.hpp"
#include "geometry/tet_measures.hpp"

namespace certimesh {

namespace {

// Stable counting sort of records by their `a` field (a vertex index < n). Afterwards
// records with equal `a` are contiguous; `starts` has n+1 bucket offsets.
template <class Rec>
std::vector<Rec> bucket_by_a(const std::vector<Rec>& in, size_t n, std::vector<uint32_t>& starts) {
  starts.assign(n + 1, 0);
  for (const Rec& r : in) ++starts[size_t(r.a) + 1];
  for (size_t i = 0; i < n; ++i) starts[i + 1] += starts[i];
  std::vector<uint32_t> fill(starts.begin(), starts.end() - 1);
  std::vector<Rec> out(in.size());
  for (const Rec& r : in) out[fill[size_t(r.a)]++] = r;
  return out;
}

// One oriented triangle occurrence, stored in the bucket of its smallest vertex: the other
// two vertices (b < c) and a code whose low bit is the parity of the sorting permutation
// (the orientation) and whose high bits say where it came from: tet*4 + face for a tet
// face, 4*tets + i for boundary triangle i. 12 bytes, so a million tets need 48 MB.
struct TriRec {
  int32_t b, c;
  int32_t code;
};

struct SortedTri {
  int32_t a, b, c;
  int32_t odd;
};

SortedTri sort_tri(int32_t i, int32_t j, int32_t k) {
  // Sort with a parity count: each swap flips the orientation.
  int32_t odd = 0;
  if (i > j) std::swap(i, j), odd ^= 1;
  if (j > k) std::swap(j, k), odd ^= 1;
  if (i > j) std::swap(i, j), odd ^= 1;
  return {i, j, k, odd};
}

bool degenerate(const Triangle& t) { return t[0] == t[1] || t[1] == t[2] || t[0] == t[2]; }

}  // namespace

void validate_indices(const TetMesh& mesh, const std::string& where) {
  const int64_t nv = int64_t(mesh.vertices.size());
  for (size_t t = 0; t < mesh.tets.size(); ++t)
    for (int32_t v : mesh.tets[t])
      if (v < 0 || v >= nv)
        throw InputError(fmt::format("{}: tetrahedron {} refers to vertex {} (have {})", where, t, v, nv));
  for (size_t t = 0; t < mesh.boundary.size(); ++t)
    for (int32_t v : mesh.boundary[t])
      if (v < 0 || v >= nv)
        throw InputError(fmt::format("{}: boundary triangle {} refers to vertex {} (have {})", where, t, v, nv));
  if (!mesh.tet_region.empty() && mesh.tet_region.size() != mesh.tets.size())
    throw InputError(fmt::format("{}: {} region labels for {} tetrahedra", where, mesh.tet_region.size(),
                                 mesh.tets.size()));
}

FaceCensus face_census(const TetMesh& mesh) {
  const size_t nt = mesh.tets.size(), nb = mesh.boundary.size(), nv = mesh.vertices.size();
  if (nt > size_t(INT32_MAX / 8) || 4 * nt + nb > size_t(INT32_MAX / 2))
    throw InputError(fmt::format("mesh too large for face census ({} tetrahedra)", nt));
  // Every occurrence, tet faces then boundary triangles, in one walk for both passes.
  const auto each = [&](auto&& f) {
    for (size_t t = 0; t < nt; ++t) {
      const auto& T = mesh.tets[t];
      for (int k = 0; k < 4; ++k) {
        const auto& F = kTetFaces[size_t(k)];
        f(T[size_t(F[0])], T[size_t(F[1])], T[size_t(F[2])], int32_t(4 * t) + k);
      }
    }
    for (size_t i = 0; i < nb; ++i) f(mesh.boundary[i][0], mesh.boundary[i][1], mesh.boundary[i][2], int32_t(4 * nt + i));
  };
  // Counting sort by smallest vertex, written straight into place (no second copy).
  std::vector<uint32_t> starts(nv + 1, 0);
  each([&](int32_t i, int32_t j, int32_t k, int32_t) { ++starts[size_t(std::min({i, j, k})) + 1]; });
  for (size_t v = 0; v < nv; ++v) starts[v + 1] += starts[v];
  std::vector<TriRec> recs(starts[nv]);
  {
    std::vector<uint32_t> fill(starts.begin(), starts.end() - 1);
    each([&](int32_t i, int32_t j, int32_t k, int32_t where) {
      const SortedTri s = sort_tri(i, j, k);
      recs[fill[size_t(s.a)]++] = {s.b, s.c, (where << 1) | s.odd};
    });
  }

  const int32_t first_boundary = int32_t(4 * nt);
  FaceCensus out;
  std::vector<int32_t> one_owner;  // tet*4 + face, sorted at the end for tet order
  for (size_t v = 0; v < nv; ++v) {
    TriRec* first = recs.data() + starts[v];
    TriRec* last = recs.data() + starts[v + 1];
    // Within a key, tet faces (smaller codes) come before boundary entries.
    std::sort(first, last, [](const TriRec& x, const TriRec& y) {
      return x.b != y.b ? x.b < y.b : (x.c != y.c ? x.c < y.c : x.code < y.code);
    });
    for (TriRec* g = first; g != last;) {
      TriRec* e = g;
      int owners = 0, listed = 0;
      for (; e != last && e->b == g->b && e->c == g->c; ++e) ((e->code >> 1) < first_boundary ? owners : listed)++;
      if (owners > 2) ++out.faces_with_more_than_two_owners;
      if (owners == 1) {
        one_owner.push_back(g->code >> 1);
        // Agreement: exactly one boundary entry, with the owner's (outward) orientation.
        if (listed != 1 || ((g[1].code ^ g[0].code) & 1)) ++out.boundary_mismatch;
      } else if (listed > 0) {
        ++out.boundary_mismatch;
      }
      g = e;
    }
  }
  std::sort(one_owner.begin(), one_owner.end());
  out.one_owner_faces.reserve(one_owner.size());
  for (int32_t tag : one_owner) {
    const auto& T = mesh.tets[size_t(tag / 4)];
    const auto& F = kTetFaces[size_t(tag % 4)];
    out.one_owner_faces.push_back({T[size_t(F[0])], T[size_t(F[1])], T[size_t(F[2])]});
  }
  return out;
}

std::vector<Triangle> boundary_faces(const TetMesh& mesh) {
  TetMesh view;
  view.vertices.resize(mesh.vertices.size());  // only the count matters
  view.tets = mesh.tets;
  return face_census(view).one_owner_faces;
}

SurfaceTopology surface_topology(size_t num_vertices, const std::vector<Triangle>& tris, std::vector<int32_t>* nonmanifold) {
  SurfaceTopology out;
  if (nonmanifold) nonmanifold->clear();
  out.triangles = int64_t(tris.size());
  bool closed = !tris.empty();

  // Edges: sorted key, +1 for a -> b (a < b), -1 for b -> a.
  struct EdgeRec {
    int32_t a, b;
    int32_t forward;
  };
  std::vector<EdgeRec> edges;
  edges.reserve(tris.size() * 3);
  std::vector<char> bad_vertex(num_vertices, 0), used(num_vertices, 0);
  for (const Triangle& t : tris) {
    for (int32_t v : t) used[size_t(v)] = 1;
    if (degenerate(t)) {
      closed = false;
      for (int32_t v : t) bad_vertex[size_t(v)] = 1;
    }
    for (int i = 0; i < 3; ++i) {
      const int32_t p = t[size_t(i)], q = t[size_t((i + 1) % 3)];
      if (p == q) continue;
      edges.push_back(p < q ? EdgeRec{p, q, 1} : EdgeRec{q, p, 0});
    }
  }
  for (char u : used) out.vertices += u;

  std::vector<uint32_t> starts;
  std::vector<EdgeRec> sorted = bucket_by_a(edges, num_vertices, starts);
  edges.clear();
  edges.shrink_to_fit();
  for (size_t v = 0; v < num_vertices; ++v) {
    auto* first = sorted.data() + starts[v];
    auto* last = sorted.data() + starts[v + 1];
    std::sort(first, last, [](const EdgeRec& x, const EdgeRec& y) { return x.b < y.b; });
    for (auto* g = first; g != last;) {
      int fwd = 0, bwd = 0;
      auto* e = g;
      for (; e != last && e->b == g->b; ++e) (e->forward ? fwd : bwd)++;
      ++out.edges;
      if (fwd != 1 || bwd != 1) closed = false;
      g = e;
    }
  }
  out.euler_characteristic = out.vertices - out.edges + out.triangles;
  out.closed_manifold = closed;

  // Vertex links: triangles around each vertex in CSR form.
  std::vector<uint32_t> vstart(num_vertices + 1, 0);
  for (const Triangle& t : tris)
    if (!degenerate(t))
      for (int32_t v : t) ++vstart[size_t(v) + 1];
  for (size_t i = 0; i < num_vertices; ++i) vstart[i + 1] += vstart[i];
  std::vector<std::array<int32_t, 2>> link(vstart[num_vertices]);
  {
    std::vector<uint32_t> fill(vstart.begin(), vstart.end() - 1);
    for (const Triangle& t : tris) {
      if (degenerate(t)) continue;
      for (int i = 0; i < 3; ++i)
        link[fill[size_t(t[size_t(i)])]++] = {t[size_t((i + 1) % 3)], t[size_t((i + 2) % 3)]};
    }
  }
  std::vector<std::array<int32_t, 2>> adj;
  for (size_t v = 0; v < num_vertices; ++v) {
    if (!used[v]) continue;
    if (bad_vertex[v]) {
      ++out.nonmanifold_vertices;
      if (nonmanifold) nonmanifold->push_back(int32_t(v));
      continue;
    }
    const size_t k = vstart[v + 1] - vstart[v];
    // A single cycle: every link vertex has degree 2, at least 3 of them, and one walk
    // from any of them visits all k edges before coming back.
    adj.clear();
    for (size_t i = vstart[v]; i < vstart[v + 1]; ++i) {
      adj.push_back({link[i][0], link[i][1]});
      adj.push_back({link[i][1], link[i][0]});
    }
    std::sort(adj.begin(), adj.end());
    bool cycle = k >= 3;
    for (size_t i = 0; cycle && i < adj.size(); i += 2)
      if (adj[i][0] != adj[i + 1][0] || (i + 2 < adj.size() && adj[i + 2][0] == adj[i][0]) ||
          adj[i][1] == adj[i + 1][1])
        cycle = false;
    if (cycle) {
      const int32_t start = adj[0][0];
      int32_t prev = -1, cur = start;
      size_t steps = 0;
      do {
        const auto it = std::lower_bound(adj.begin(), adj.end(), std::array<int32_t, 2>{cur, INT32_MIN});
        const int32_t nxt = ((*it)[1] != prev) ? (*it)[1] : (*(it + 1))[1];
        prev = cur;
        cur = nxt;
        ++steps;
      } while (cur != start && steps <= k);
      cycle = steps == k;
    }
    if (!cycle) {
      ++out.nonmanifold_vertices;
      if (nonmanifold) nonmanifold->push_back(int32_t(v));
    }
  }
  return out;
}

CompactSurface compact_boundary(const TetMesh& mesh) {
  CompactSurface out;
  std::vector<int32_t> map(mesh.vertices.size(), -1);
  for (const Triangle& t : mesh.boundary)
    for (int32_t v : t) map[size_t(v)] = 0;
  for (size_t v = 0; v < map.size(); ++v)
    if (map[v] == 0) {
      map[v] = int32_t(out.vertices.size());
      out.vertices.push_back(mesh.vertices[v]);
    }
  out.triangles.reserve(mesh.boundary.size());
  for (const Triangle& t : mesh.boundary) out.triangles.push_back({map[size_t(t[0])], map[size_t(t[1])], map[size_t(t[2])]});
  return out;
}

}  // namespace certimesh
