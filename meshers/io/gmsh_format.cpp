#include "meshers/io/gmsh_format.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <unordered_map>

#include "geometry/errors.hpp"
#include "meshers/io/output_file.hpp"
#include "meshers/io/text_scanner.hpp"

namespace certimesh {

void write_gmsh(const TetMesh& mesh, const std::string& path) {
  // Entity bounding boxes: the whole mesh's box is a valid (loose) box for every entity.
  Vec3d lo{0, 0, 0}, hi{0, 0, 0};
  if (!mesh.vertices.empty()) lo = hi = mesh.vertices[0];
  for (const Vec3d& p : mesh.vertices)
    for (int i = 0; i < 3; ++i) lo[i] = std::min(lo[i], p[i]), hi[i] = std::max(hi[i], p[i]);

  std::vector<int> labels;  // distinct region labels, sorted; entity tag = index + 1
  if (mesh.tet_region.empty()) {
    if (!mesh.tets.empty()) labels.push_back(1);
  } else {
    for (int8_t r : mesh.tet_region) labels.push_back(r);
    std::sort(labels.begin(), labels.end());
    labels.erase(std::unique(labels.begin(), labels.end()), labels.end());
  }
  const bool has_surface = !mesh.boundary.empty();

  OutputFile out(path);
  out.print("$MeshFormat\n4.1 0 8\n$EndMeshFormat\n");
  out.print("$Entities\n0 0 {} {}\n", has_surface ? 1 : 0, labels.size());
  const auto box = [&] { out.print("{} {} {} {} {} {}", lo.x, lo.y, lo.z, hi.x, hi.y, hi.z); };
  if (has_surface) {
    out.print("1 ");
    box();
    out.print(" 1 1 0\n");  // physical tag 1, no bounding curves
  }
  for (size_t i = 0; i < labels.size(); ++i) {
    out.print("{} ", i + 1);
    box();
    out.print(" 1 {} {}\n", labels[i], has_surface ? "1 1" : "0");
  }
  out.print("$EndEntities\n");

  const size_t nv = mesh.vertices.size();
  out.print("$Nodes\n{} {} {} {}\n", nv ? 1 : 0, nv, nv ? 1 : 0, nv);
  if (nv) {
    // Nodes are classified on the first volume (or the surface for a surface-only mesh).
    out.print("{} 1 0 {}\n", labels.empty() ? 2 : 3, nv);
    for (size_t i = 0; i < nv; ++i) out.print("{}\n", i + 1);
    for (const Vec3d& p : mesh.vertices) out.print("{} {} {}\n", p.x, p.y, p.z);
  }
  out.print("$EndNodes\n");

  const size_t ne = mesh.tets.size() + mesh.boundary.size();
  out.print("$Elements\n{} {} {} {}\n", labels.size() + (has_surface ? 1 : 0), ne, ne ? 1 : 0, ne);
  // Element tag = tet index + 1, so regions can be grouped in blocks and order restored.
  for (size_t i = 0; i < labels.size(); ++i) {
    size_t n = 0;
    for (size_t t = 0; t < mesh.tets.size(); ++t)
      n += (mesh.tet_region.empty() || mesh.tet_region[t] == labels[i]);
    out.print("3 {} 4 {}\n", i + 1, n);
    for (size_t t = 0; t < mesh.tets.size(); ++t) {
      if (!mesh.tet_region.empty() && mesh.tet_region[t] != labels[i]) continue;
      const auto& T = mesh.tets[t];
      out.print("{} {} {} {} {}\n", t + 1, T[0] + 1, T[1] + 1, T[2] + 1, T[3] + 1);
    }
  }
  if (has_surface) {
    out.print("2 1 2 {}\n", mesh.boundary.size());
    for (size_t i = 0; i < mesh.boundary.size(); ++i) {
      const auto& B = mesh.boundary[i];
      out.print("{} {} {} {}\n", mesh.tets.size() + i + 1, B[0] + 1, B[1] + 1, B[2] + 1);
    }
  }
  out.print("$EndElements\n");
  out.close();
}

namespace {

// Nodes per element for the types we may meet and skip (Gmsh's numbering).
int nodes_per_element(int64_t type) {
  switch (type) {
    case 1: return 2;   case 2: return 3;   case 3: return 4;   case 4: return 4;
    case 5: return 8;   case 6: return 6;   case 7: return 5;   case 8: return 3;
    case 9: return 6;   case 10: return 9;  case 11: return 10; case 12: return 27;
    case 13: return 18; case 14: return 14; case 15: return 1;  case 16: return 8;
    case 17: return 20; case 18: return 15; case 19: return 13;
    default: return 0;
  }
}

void skip_section(TextScanner& in, std::string_view name) {
  const std::string end = "$End" + std::string(name.substr(1));
  while (true) {
    const std::string_view t = in.next();
    if (t.empty()) in.fail(fmt::format("unexpected end of file in section {}", name));
    if (t == end) return;
  }
}

}  // namespace

TetMesh read_gmsh(const std::string& path) { return parse_gmsh(read_file_bytes(path), path); }

TetMesh parse_gmsh(std::string_view text, const std::string& path) {
  TextScanner in(path, text);
  TetMesh mesh;
  bool have_format = false, have_nodes = false;
  std::map<int64_t, int64_t> volume_physical;  // volume entity tag -> first physical tag
  std::vector<int32_t> dense;                   // node tag -> index (dense tags)
  std::unordered_map<int64_t, int32_t> sparse;  // node tag -> index (sparse tags)
  bool use_dense = true;
  struct Tagged {
    int64_t tag;
    int64_t entity;
    std::array<int32_t, 4> v;
  };
  std::vector<Tagged> tets, tris;

  const auto node_index = [&](int64_t tag) -> int32_t {
    if (use_dense) {
      if (tag >= 0 && size_t(tag) < dense.size() && dense[size_t(tag)] >= 0) return dense[size_t(tag)];
    } else if (auto it = sparse.find(tag); it != sparse.end()) {
      return it->second;
    }
    in.fail(fmt::format("element refers to unknown node {}", tag));
  };

  while (true) {
    const std::string_view sec = in.next();
    if (sec.empty()) break;
    if (sec.front() != '$') in.fail(fmt::format("expected a section like $Nodes, got '{}'", sec.substr(0, 40)));
    if (!have_format && sec != "$MeshFormat") in.fail("not a Gmsh file: it must start with $MeshFormat");
    if (sec == "$MeshFormat") {
      const std::string_view version = in.token("format version");
      if (version != "4.1") in.fail(fmt::format("only MSH 4.1 is supported, this is version {}", version.substr(0, 20)));
      if (in.integer("file type") != 0) in.fail("binary MSH is not supported (file type must be 0)");
      in.integer("data size");
      in.expect("$EndMeshFormat");
      have_format = true;
    } else if (sec == "$Entities") {
      int64_t n[4];
      for (auto& c : n) c = in.count("entity count", 8);
      for (int dim = 0; dim < 4; ++dim)
        for (int64_t e = 0; e < n[dim]; ++e) {
          const int64_t tag = in.integer("entity tag");
          for (int k = 0; k < (dim == 0 ? 3 : 6); ++k) in.real("entity bounding box");
          const int64_t nphys = in.count("physical tag count", 2);
          for (int64_t k = 0; k < nphys; ++k) {
            const int64_t p = in.integer("physical tag");
            if (dim == 3 && k == 0) volume_physical[tag] = p;
          }
          if (dim > 0) {
            const int64_t nb = in.count("bounding entity count", 2);
            for (int64_t k = 0; k < nb; ++k) in.integer("bounding entity tag");
          }
        }
      in.expect("$EndEntities");
    } else if (sec == "$Nodes") {
      const int64_t blocks = in.count("node block count", 8);
      const int64_t total = in.count("node count", 8);
      if (total > INT32_MAX) in.fail("too many nodes");
      in.integer("min node tag");
      const int64_t max_tag = in.integer("max node tag");
      use_dense = max_tag >= 0 && max_tag <= 4 * total + 1024;
      if (use_dense) dense.assign(size_t(max_tag) + 1, -1);
      mesh.vertices.reserve(size_t(total));
      std::vector<int64_t> tags;
      for (int64_t b = 0; b < blocks; ++b) {
        const int64_t dim = in.integer_in("entity dimension", 0, 3);
        in.integer("entity tag");
        const int64_t parametric = in.integer_in("parametric flag", 0, 1);
        const int64_t n = in.count("nodes in block", 2);
        if (int64_t(mesh.vertices.size()) + n > total) in.fail("node blocks hold more nodes than declared");
        tags.resize(size_t(n));
        for (auto& t : tags) {
          t = in.integer("node tag");
          const int32_t idx = int32_t(mesh.vertices.size() + size_t(&t - tags.data()));
          if (use_dense) {
            if (t < 0 || t > max_tag) in.fail(fmt::format("node tag {} outside [min, max] tag range", t));
            if (dense[size_t(t)] >= 0) in.fail(fmt::format("duplicate node tag {}", t));
            dense[size_t(t)] = idx;
          } else if (!sparse.emplace(t, idx).second) {
            in.fail(fmt::format("duplicate node tag {}", t));
          }
        }
        for (int64_t i = 0; i < n; ++i) {
          const double x = in.real("x"), y = in.real("y"), z = in.real("z");
          if (parametric)
            for (int64_t k = 0; k < dim; ++k) in.real("parametric coordinate");
          mesh.vertices.push_back({x, y, z});
        }
      }
      if (int64_t(mesh.vertices.size()) != total) in.fail("node blocks hold fewer nodes than declared");
      in.expect("$EndNodes");
      have_nodes = true;
    } else if (sec == "$Elements") {
      if (!have_nodes) in.fail("$Elements before $Nodes");
      const int64_t blocks = in.count("element block count", 8);
      in.count("element count", 4);
      in.integer("min element tag");
      in.integer("max element tag");
      for (int64_t b = 0; b < blocks; ++b) {
        const int64_t dim = in.integer_in("entity dimension", 0, 3);
        const int64_t entity = in.integer("entity tag");
        const int64_t type = in.integer("element type");
        const int nn = nodes_per_element(type);
        if (nn == 0) in.fail(fmt::format("unsupported element type {}", type));
        const int64_t n = in.count("elements in block", 2 * (nn + 1));
        for (int64_t i = 0; i < n; ++i) {
          Tagged e{in.integer("element tag"), entity, {0, 0, 0, 0}};
          for (int k = 0; k < nn; ++k) {
            const int32_t v = node_index(in.integer("element node tag"));
            if (k < 4) e.v[size_t(k)] = v;
          }
          if (type == 4 && dim == 3) tets.push_back(e);
          if (type == 2 && dim == 2) tris.push_back(e);
        }
      }
      in.expect("$EndElements");
    } else {
      skip_section(in, sec);
    }
  }
  if (!have_format) in.fail("not a Gmsh file (empty)");

  const auto by_tag = [](const Tagged& a, const Tagged& b) { return a.tag < b.tag; };
  std::stable_sort(tets.begin(), tets.end(), by_tag);
  std::stable_sort(tris.begin(), tris.end(), by_tag);
  mesh.tets.reserve(tets.size());
  mesh.tet_region.reserve(tets.size());
  for (const Tagged& t : tets) {
    const auto it = volume_physical.find(t.entity);
    const int64_t label = it != volume_physical.end() ? it->second : t.entity;
    if (label < -128 || label > 127)
      throw InputError(fmt::format("{}: region label {} of tetrahedron {} does not fit in int8", path, label, t.tag));
    mesh.tets.push_back(t.v);
    mesh.tet_region.push_back(int8_t(label));
  }
  for (const Tagged& t : tris) mesh.boundary.push_back({t.v[0], t.v[1], t.v[2]});
  return mesh;
}

}  // namespace certimesh
