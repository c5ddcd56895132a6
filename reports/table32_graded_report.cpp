#include "reports/table32_graded_report.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "cases/graded_cases.hpp"
#include "geometry/tet_measures.hpp"
#include "meshers/stuffing/alpha_table.hpp"
#include "verifier/table33.hpp"

namespace certimesh::reports {
namespace {

using stuffing::column_bound;
std::string vec(const Vec3i& v) { return "(" + std::to_string(v.x) + "," + std::to_string(v.y) + "," + std::to_string(v.z) + ")"; }
// Which part of the graded grid attains a column: leaf BCC tetrahedra or a graded class.
std::string source(const verifier::ColumnResult& c, bool from_extension) {
  if (!from_extension) return "leaf BCC";
  const auto colon = c.case_id.find(':');
  return c.case_id.substr(0, colon);
}


}  // namespace

nlohmann::json graded_classes_json() {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& g : cases::graded_classes()) {
    nlohmann::json j;
    j["tag"] = g.tag;
    j["kind"] = cases::graded_kind_name(g.kind);
    j["level"] = g.level == 0 ? "0 (leaf)" : "≥ 1";
    j["vertices"] = nlohmann::json::array();
    for (int k = 0; k < 4; ++k) {
      nlohmann::json dirs = nlohmann::json::array();
      for (int d : g.warp_directions[k]) dirs.push_back(vec(bcc::kDirections[d]));
      j["vertices"].push_back({{"at", vec(g.v[k])}, {"warps_along", dirs}});
    }
    if (g.has_base_cube) j["cube_across_base_not_a_leaf"] = vec(g.base_cube);
    if (g.protected_face >= 0) {
      nlohmann::json f = nlohmann::json::array();
      for (int i = 0; i < 3; ++i) f.push_back(kTetFaces[g.protected_face][i]);
      j["extra_octants_protect_face"] = f;
    }
    out.push_back(j);
  }
  return out;
}

nlohmann::json table33_json() {
  nlohmann::json out = nlohmann::json::array();
  const auto ours = verifier::table33();
  for (size_t i = 0; i < ours.size(); ++i) {
    const auto& q = ours[i];
    const auto& pub = stuffing::published_table33()[i];
    nlohmann::json d = nlohmann::json::array();
    bool match = true;
    for (int e = 0; e < 6; ++e) {
      d.push_back({q.dihedral_deg[size_t(e)][0], q.dihedral_deg[size_t(e)][1]});
      match &= q.dihedral_deg[size_t(e)][0] <= pub.dihedral_deg[size_t(e)] + 1e-9 && pub.dihedral_deg[size_t(e)] - 1e-9 <= q.dihedral_deg[size_t(e)][1];
    }
    char buf[16];
    std::snprintf(buf, sizeof buf, "%.3f", 0.5 * (q.radius_edge[0] + q.radius_edge[1]));
    match &= std::stod(buf) == pub.radius_edge && q.kind == pub.kind;
    out.push_back({{"kind", q.kind}, {"class", q.tag}, {"dihedral_deg", d}, {"radius_edge", {q.radius_edge[0], q.radius_edge[1]}},
                   {"published_dihedral_deg", pub.dihedral_deg}, {"published_radius_edge", pub.radius_edge}, {"matches_published", match}});
  }
  return out;
}

nlohmann::json graded_table32_json(const std::vector<verifier::GradedRowResult>& rows, const Table32Meta& meta) {
  nlohmann::json j = table32_meta_json(meta, "3.2 (graded meshes, §3.5.3)", "certimesh prove table-3.2-graded");
  j["variants"] = {{"thesis", "extra leaf octants as §3.5.3 states them"}, {"none", "no extra leaf octants"},
                   {"diagonal", "certimesh's rule: a leaf face with two violated opposite corners gets the leaf across it"},
                   {"double-sided", "double-sided rows: both regions graded (diagonal rule), tetrahedra with four warped vertices kept"}};
  j["graded_classes"] = graded_classes_json();
  j["table_3_3"] = table33_json();
  j["rows"] = nlohmann::json::array();
  for (const auto& r : rows) {
    nlohmann::json row = row_spec_json(r.row, r.spec);
    const auto& pub = stuffing::published_graded_bounds(r.row);
    const auto& uni = stuffing::published_bounds(r.row);
    for (int c = 0; c < verifier::kColumns; ++c) {
      nlohmann::json o;
      const double p = column_bound(pub, c), u = column_bound(uni, c);
      o["published"] = std::isnan(p) ? nlohmann::json(nullptr) : nlohmann::json(p);
      o["asterisk"] = stuffing::published_asterisk(r.row, c);
      o["uniform_bound"] = r.uniform.column[c].bounded ? nlohmann::json(std::stod(bound_cell(r.uniform.column[c], c))) : nlohmann::json(nullptr);
      for (const auto& v : r.variants) {
        nlohmann::json x = column_json(v.combined[c], c);
        x["attained_by"] = source(v.combined[c], v.from_extension[c]);
        x["extension_bound"] = v.extension.column[c].bounded ? nlohmann::json(std::stod(bound_cell(v.extension.column[c], c))) : nlohmann::json(nullptr);
        x["matches_published"] = matches_published(v.combined[c], c, p);
        x["matches_uniform_table"] = matches_published(v.combined[c], c, u);
        o[v.name] = x;
      }
      row[verifier::column_name(verifier::Column(c))] = o;
    }
    nlohmann::json fp;
    fp["uniform"] = r.uniform.case_fingerprint;
    for (const auto& v : r.variants)
      fp[v.name] = {{"hash", v.extension.case_fingerprint}, {"cases", v.extension.cases}, {"per_class", v.extension.per_class}, {"removed_by_rule", v.extension.removed_by_rule},
                    {"subproblems", {{"dihedral", v.extension.dihedral_problems}, {"plane", v.extension.plane_problems}, {"degenerate_cases", v.extension.degenerate_cases}}}};
    row["case_fingerprint"] = fp;
    row["seconds"] = r.seconds;
    j["rows"].push_back(row);
  }
  return j;
}

namespace {

bool has_variant(const verifier::GradedRowResult& r, const std::string& name) {
  for (const auto& v : r.variants)
    if (v.name == name) return true;
  return false;
}

// The rows that have the variant.
void variant_table(std::ostringstream& m, const std::vector<verifier::GradedRowResult>& rows, const std::string& name, bool against_graded) {
  m << "| row | min dihedral | max dihedral | min plane | max plane | min exposed plane | max exposed plane |\n";
  m << "|---:|---:|---:|---:|---:|---:|---:|\n";
  for (const auto& r : rows) {
    if (!has_variant(r, name)) continue;
    const auto& pub = against_graded ? stuffing::published_graded_bounds(r.row) : stuffing::published_bounds(r.row);
    const auto& v = r.variant(name);
    m << "| " << r.row << " |";
    for (int c = 0; c < verifier::kColumns; ++c) {
      const double p = column_bound(pub, c);
      m << " " << (stuffing::published_asterisk(r.row, c) ? "*" : "") << bound_cell(v.combined[c], c);
      if (matches_published(v.combined[c], c, p)) m << " ✓";
      else m << " ✗ (" << (std::isnan(p) ? "n/a" : four(p)) << ")";
      if (v.from_extension[c]) m << " [" << source(v.combined[c], true) << "]";
      m << loose_mark(v.combined[c]) << " |";
    }
    m << "\n";
  }
  std::vector<std::pair<std::string, const verifier::ColumnResult*>> entries;
  for (const auto& r : rows) {
    if (!has_variant(r, name)) continue;  // double-sided exists on rows 6-8 only
    for (int c = 0; c < verifier::kColumns; ++c)
      entries.push_back({"row " + std::to_string(r.row) + " " + verifier::column_name(verifier::Column(c)), &r.variant(name).combined[c]});
  }
  m << loose_footnote(entries);
}

}  // namespace

std::string graded_table32_markdown(const std::vector<verifier::GradedRowResult>& rows, const Table32Meta& meta) {
  std::ostringstream m;
  m << "# Table 3.2 for graded meshes (thesis §3.5.3), proven by certimesh\n\n";
  m << "Generated by `certimesh prove table-3.2-graded` (" << meta.arith << " backend, tolerance " << meta.tolerance_deg << "°, stencil table "
    << meta.stencil_fingerprint << "). A graded mesh's tetrahedra are the uniform mesher's stencil tetrahedra from leaf BCC "
    << "tetrahedra, plus whole background tetrahedra of the five classes below with their vertices warped. Each bound is the worse "
    << "of the uniform proof and the branch and bound over the graded classes' cases, rounded outward to 4 decimals. `*` marks the "
    << "thesis's asterisked entries (they need the extra leaf octants); [tag] names the graded class that attains a bound (no tag: a "
    << "leaf BCC tetrahedron, i.e. the uniform table). Three ways to protect leaf half-pyramids are proven; see "
    << "reports/discrepancies.md for the configurations, meshed by the real graded mesher, that explain where they differ from §3.5.3.\n\n";
  m << "## With the extra leaf octants of §3.5.3\n\n✓: equals the thesis's graded value (Table 3.2 with its daggered entries at 158.1918° and "
    << "147.0470°); ✗ shows the thesis's value.\n\n";
  variant_table(m, rows, "thesis", true);
  m << "\n## With certimesh's diagonal octants (`stuff --graded`'s default)\n\nA leaf with a face whose two opposite corners are violated "
    << "gets the leaf across that face, whatever its centre. ✓: equals the uniform Table 3.2.\n\n";
  variant_table(m, rows, "diagonal", false);
  m << "\n## Without extra leaf octants\n\n✓: equals the thesis's graded value.\n\n";
  variant_table(m, rows, "none", true);
  m << "\n## Double-sided graded meshes (`stuff --graded --double-sided`), the double-sided rows\n\nBoth regions graded, with "
    << "certimesh's diagonal octants; region 2 is the inside of −f and its cases are region 1's, and a tetrahedron of any kind "
    << "with four warped vertices is kept on one side, as the double-sided rows keep quadruple-zero BCC tetrahedra "
    << "(cases/graded_cases.hpp). ✓: equals the uniform Table 3.2 (whose double-sided rows count quadruple-zero BCC "
    << "tetrahedra).\n\n";
  variant_table(m, rows, "double-sided", false);
  m << "\n## Witnesses (extra octants of §3.5.3)\n\n| row | column | bound | witness (MPFR) | case | angle |\n|---:|---|---:|---:|---|---|\n";
  for (const auto& r : rows)
    for (int c = 0; c < verifier::kColumns; ++c) {
      const auto& col = r.variant("thesis").combined[c];
      if (!col.bounded) {
        m << "| " << r.row << " | " << verifier::column_name(verifier::Column(c)) << " | n/a | | `" << col.case_id << "` | " << col.angle << " |\n";
        continue;
      }
      char w[32];
      std::snprintf(w, sizeof w, "%.7f", col.witness);
      m << "| " << r.row << " | " << verifier::column_name(verifier::Column(c)) << " | " << bound_cell(col, c) << " | " << w << " | `" << col.case_id
        << "` | " << col.angle << " |\n";
    }
  m << "\n## Table 3.3, enclosed\n\nThe four kinds, measured with MPFR intervals (128 bits) on the tetrahedra the proof enumerates; "
    << "each angle is printed to 4 decimals and its enclosure contains the thesis's value.\n\n| kind | class | dihedral angles | radius-edge ratio | thesis |\n|---|---|---|---:|---|\n";
  for (const auto& q : table33_json()) {
    m << "| " << q["kind"].get<std::string>() << " | " << q["class"].get<std::string>() << " |";
    for (const auto& d : q["dihedral_deg"]) m << " " << four(0.5 * (d[0].get<double>() + d[1].get<double>()));
    char r[16];
    std::snprintf(r, sizeof r, "%.4f", 0.5 * (q["radius_edge"][0].get<double>() + q["radius_edge"][1].get<double>()));
    m << " | " << r << " | " << (q["matches_published"].get<bool>() ? "✓" : "✗") << " |\n";
  }
  m << "\n## The graded background classes\n\n"
    << "Coordinates are the leaf lattice's doubled coordinates (a leaf cube has width 2). A vertex warps only toward a negative "
    << "neighbour along a cut leaf edge, by less than α of it, and only along the directions listed: a cut leaf edge has all its leaf "
    << "BCC tetrahedra (its fan) in the grid, and the fan must fit beside the class's tetrahedron (level 0: no fan tetrahedron overlaps "
    << "it and none needs the cube across the half-pyramid's base, which is not a leaf; level ≥ 1: no leaf cube of the fan overlaps it). "
    << "Every fan cube has the vertex as a corner, so admissibility at level ≥ 1 depends only on the tetrahedron's cone at the vertex: "
    << "a level-L tetrahedron is similar to the level-1 one with warps 2^(1−L) times as long, so the level-1 cases contain every level ≥ 1. "
    << "A lattice point with f = 0 makes all eight leaf cubes around it leaves (the Continuation Condition), so no vertex of these "
    << "classes is an unwarped zero; a face counts as exposable whenever its three vertices are warped (an over-approximation). "
    << "With ordered warping and α_short = 1/2 (row 13), rule red-target-neighbours-warp also holds: the point a vertex warps toward "
    << "never warped, so no cut violated it, and each of its positive red neighbours is violated by a surviving cut and warps. Leaf BCC "
    << "tetrahedra are the uniform grid's. These facts hold when continuation finds every cube the isosurface meets, the thesis's "
    << "standing assumption. tests/test_graded_proof.cpp checks on real graded meshes that every whole background tetrahedron is "
    << "similar to a class and moved its vertices only along the listed directions.\n\n";
  m << "| class | kind | level | vertices (warp directions) |\n|---|---|---|---|\n";
  for (const auto& g : cases::graded_classes()) {
    m << "| " << g.tag << " | " << cases::graded_kind_name(g.kind) << " | " << (g.level == 0 ? "0 (leaf)" : "≥ 1") << " |";
    for (int k = 0; k < 4; ++k) {
      m << " " << vec(g.v[k]) << ":";
      if (g.warp_directions[k].empty()) m << " fixed";
      for (int d : g.warp_directions[k]) m << " " << vec(bcc::kDirections[d]);
      m << (k < 3 ? ";" : "");
    }
    m << " |\n";
  }
  m << "\nCases per row (extra octants of §3.5.3 / none / diagonal; double-sided):";
  for (const auto& r : rows) {
    m << " row " << r.row << ": " << r.variant("thesis").extension.cases << " / " << r.variant("none").extension.cases << " / "
      << r.variant("diagonal").extension.cases;
    if (has_variant(r, "double-sided")) m << "; " << r.variant("double-sided").extension.cases;
    m << (&r == &rows.back() ? ".\n" : ";");
  }
  return m.str();
}

}  // namespace certimesh::reports
