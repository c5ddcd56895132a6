#include "cases/scheme.hpp"

#include <bit>
#include <cstdlib>
#include <numeric>
#include <fstream>
#include <map>
#include <tuple>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "geometry/errors.hpp"
#include "geometry/tet_measures.hpp"

namespace certimesh::cases {
namespace {

using nlohmann::json;

struct Reader {
  std::string where;
  [[noreturn]] void fail(const std::string& what) const { throw InputError(where + ": " + what); }

  const json& at(const json& obj, const char* key, const std::string& path) const {
    if (!obj.is_object() || !obj.contains(key)) fail(path + " has no \"" + key + "\"");
    return obj.at(key);
  }
  void only_keys(const json& obj, std::set<std::string> allowed, const std::string& path) const {
    for (const auto& [k, v] : obj.items())
      if (!allowed.count(k)) fail(path + ": unknown key \"" + k + "\"");
  }
  int64_t integer(const json& v, const std::string& path, int64_t lo, int64_t hi) const {
    if (!v.is_number_integer()) fail(path + " must be an integer");
    const int64_t x = v.get<int64_t>();
    if (x < lo || x > hi) fail(path + " must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
    return x;
  }
  Vec3i vec(const json& v, const std::string& path) const {
    if (!v.is_array() || v.size() != 3) fail(path + " must be [x, y, z]");
    // Case segments store coordinates in int8 (the congruence keys): keep them small.
    return {integer(v[0], path + "[0]", -64, 64), integer(v[1], path + "[1]", -64, 64), integer(v[2], path + "[2]", -64, 64)};
  }
  bool boolean(const json& obj, const char* key, const std::string& path) const {
    const json& v = at(obj, key, path);
    if (!v.is_boolean()) fail(path + "." + key + " must be true or false");
    return v.get<bool>();
  }
  std::string string(const json& obj, const char* key, const std::string& path) const {
    const json& v = at(obj, key, path);
    if (!v.is_string()) fail(path + "." + key + " must be a string");
    return v.get<std::string>();
  }
  int vertex_mask(const json& v, size_t n, const std::string& path) const {
    if (!v.is_array() || v.size() != n) fail(path + " must list " + std::to_string(n) + " vertex indices");
    int mask = 0;
    for (size_t i = 0; i < n; ++i) mask |= 1 << integer(v[i], path, 0, 3);
    if (std::popcount(unsigned(mask)) != int(n)) fail(path + " repeats a vertex");
    return mask;
  }
};

uint32_t parse_rules(const Reader& r, const json& list, const std::string& path) {
  if (!list.is_array()) r.fail(path + " must be a list of rule names");
  uint32_t rules = 0;
  for (const auto& name : list) {
    if (!name.is_string()) r.fail(path + " must be a list of rule names");
    bool known = false;
    for (Rule rule : all_rules())
      if (name.get<std::string>() == rule_name(rule)) {
        rules |= rule;
        known = true;
      }
    if (!known) r.fail(path + ": unknown rule \"" + name.get<std::string>() + "\"");
  }
  return rules;
}

std::pair<int, int> parse_alpha_scale(const Reader& r, const json& sc, const std::string& p) {
  if (!sc.is_array() || sc.size() != 2) r.fail(p + " must be [p, q]");
  int num = int(r.integer(sc[0], p + "[0]", 1, 8)), den = int(r.integer(sc[1], p + "[1]", 1, 8));
  if (num > den) r.fail(p + " must be at most 1 (p <= q)");
  const int g = std::gcd(num, den);
  return {num / g, den / g};
}

bcc::EdgeColor parse_color(const Reader& r, const json& obj, const std::string& p) {
  const std::string cls = r.string(obj, "class", p);
  if (cls != "black" && cls != "red") r.fail(p + ".class must be \"black\" or \"red\" (the α classes of format 1)");
  return cls == "black" ? bcc::EdgeColor::Black : bcc::EdgeColor::Red;
}

int parse_signs(const Reader& r, const json& v, const std::string& p) {
  if (!v.is_string() || v.get<std::string>().size() != 4) r.fail(p + " must be four of '+', '0', '-'");
  const std::string t = v.get<std::string>();
  int pattern = 0, scale = 1;
  for (char ch : t) {
    if (ch != '+' && ch != '0' && ch != '-') r.fail(p + " must be four of '+', '0', '-'");
    pattern += (ch == '-' ? 0 : ch == '0' ? 1 : 2) * scale;
    scale *= 3;
  }
  return pattern;
}

// Format 3: a class's "edges" and "stencils" (cases/scheme.hpp).
void parse_cut_part(const Reader& r, const json& c, const std::string& path, WholeClass& w) {
  const json& es = r.at(c, "edges", path);
  if (!es.is_array() || es.size() != 6) r.fail(path + ".edges must list the six tetrahedron edges");
  for (int e = 0; e < 6; ++e) {
    const std::string p = path + ".edges[" + std::to_string(e) + "]";
    r.only_keys(es[e], {"class", "alpha_scale", "clamp"}, p);
    w.edges[e].color = parse_color(r, es[e], p);
    if (es[e].contains("clamp")) w.edges[e].clamp = r.boolean(es[e], "clamp", p);
    const json& sc = r.at(es[e], "alpha_scale", p);
    if (!sc.is_array() || sc.size() != 2) r.fail(p + ".alpha_scale must be [[p0, q0], [p1, q1]]");
    for (int i = 0; i < 2; ++i) std::tie(w.edges[e].num[i], w.edges[e].den[i]) = parse_alpha_scale(r, sc[i], p + ".alpha_scale[" + std::to_string(i) + "]");
  }
  const json& ss = r.at(c, "stencils", path);
  if (!ss.is_array()) r.fail(path + ".stencils must be a list");
  std::map<int, ClassStencil> by_pattern;
  for (size_t i = 0; i < ss.size(); ++i) {
    const std::string p = path + ".stencils[" + std::to_string(i) + "]";
    r.only_keys(ss[i], {"signs", "triangulations"}, p);
    ClassStencil st;
    st.pattern = parse_signs(r, r.at(ss[i], "signs", p), p + ".signs");
    const json& ts = r.at(ss[i], "triangulations", p);
    if (!ts.is_array() || ts.empty()) r.fail(p + ".triangulations must be a non-empty list");
    for (size_t a = 0; a < ts.size(); ++a) {
      const std::string pa = p + ".triangulations[" + std::to_string(a) + "]";
      if (!ts[a].is_array()) r.fail(pa + " must be a list of tetrahedra");
      StencilTets t;
      for (const auto& x : ts[a]) {
        if (!x.is_array() || x.size() != 4) r.fail(pa + ": a tetrahedron is four refs");
        std::array<uint8_t, 4> refs{};
        for (int k = 0; k < 4; ++k) refs[k] = uint8_t(r.integer(x[k], pa, 0, 9));
        t.push_back(refs);
      }
      const std::string why = triangulation_error(w.v, st.pattern, t);
      if (!why.empty()) r.fail(pa + ": not a triangulation of the kept region (" + why + ")");
      st.triangulations.push_back(t);
    }
    if (!by_pattern.emplace(st.pattern, st).second) r.fail(p + ": pattern " + ss[i]["signs"].get<std::string>() + " listed twice");
  }
  for (int pat : cut_patterns()) {
    if (!by_pattern.count(pat)) r.fail(path + ".stencils: a cut sign pattern has no stencil (every pattern with a + and a - vertex needs one)");
    w.stencils.push_back(by_pattern.at(pat));
  }
  if (by_pattern.size() != w.stencils.size()) r.fail(path + ".stencils: a pattern without both a + and a - vertex (those are output whole)");
  w.cut = true;
}

WholeClass parse_class(const Reader& r, const json& c, const std::string& path, int format) {
  if (format >= 3) r.only_keys(c, {"tag", "kind", "level", "vertices", "warp_directions", "protected_face", "diagonal", "edges", "stencils"}, path);
  else r.only_keys(c, {"tag", "kind", "level", "vertices", "warp_directions", "protected_face", "diagonal"}, path);
  WholeClass w;
  w.tag = r.string(c, "tag", path);
  if (w.tag.empty() || w.tag.find_first_of(":, ") != std::string::npos) r.fail(path + ".tag must be non-empty without ':', ',' or spaces");
  w.kind = r.string(c, "kind", path);
  w.level = int(r.integer(r.at(c, "level", path), path + ".level", 0, 30));
  const json& vs = r.at(c, "vertices", path);
  if (!vs.is_array() || vs.size() != 4) r.fail(path + ".vertices must list four points");
  for (int k = 0; k < 4; ++k) w.v[k] = r.vec(vs[k], path + ".vertices[" + std::to_string(k) + "]");
  if (orient6(w.v[0], w.v[1], w.v[2], w.v[3]) <= 0) r.fail(path + ".vertices must be positively oriented (and not coplanar)");
  const json& ws = r.at(c, "warp_directions", path);
  if (!ws.is_array() || ws.size() != 4) r.fail(path + ".warp_directions must hold one list per vertex");
  for (int k = 0; k < 4; ++k) {
    const std::string p = path + ".warp_directions[" + std::to_string(k) + "]";
    if (!ws[k].is_array()) r.fail(p + " must be a list of directions");
    for (const auto& d : ws[k]) {
      Warp wp;
      if (d.is_object()) {
        if (format >= 2) r.only_keys(d, {"d", "class", "odd_end", "alpha_scale"}, p);
        else r.only_keys(d, {"d", "class", "odd_end"}, p);
        wp.D = r.vec(r.at(d, "d", p), p + ".d");
        wp.color = parse_color(r, d, p);
        wp.odd_end = r.boolean(d, "odd_end", p);
        if (wp.D == Vec3i{0, 0, 0}) r.fail(p + ": a zero warp direction");
        if (d.contains("alpha_scale")) std::tie(wp.scale_num, wp.scale_den) = parse_alpha_scale(r, d["alpha_scale"], p + ".alpha_scale");
      } else {
        wp.D = r.vec(d, p);
        wp.leaf_direction = bcc::direction_index(wp.D);
        if (wp.leaf_direction < 0)
          r.fail(p + ": " + d.dump() + " is not a leaf-lattice edge direction (give {\"d\", \"class\", \"odd_end\"} for other edges)");
        wp.color = bcc::direction_color(wp.leaf_direction);
        wp.odd_end = bcc::parity(w.v[k]) == 1;
      }
      for (const auto& e : w.warps[k])
        if (e.D == wp.D) r.fail(p + ": " + d.dump() + " listed twice");
      for (int u = 0; u < 4; ++u)
        if (w.v[k] + wp.D == w.v[u]) r.fail(p + ": " + d.dump() + " aims at vertex " + std::to_string(u) + " of the class, which is never negative");
      w.warps[k].push_back(wp);
    }
  }
  if (c.contains("edges") || c.contains("stencils")) parse_cut_part(r, c, path, w);
  const int sc = w.scale();
  for (int k = 0; k < 4; ++k) {
    for (int a = 0; a < 3; ++a)
      if (std::abs(sc * w.v[k][a]) > 64) r.fail(path + ": the class scaled by its alpha_scale denominators (" + std::to_string(sc) + ") leaves the coordinate range [-64, 64]");
    for (const Warp& wp : w.warps[k])
      for (int a = 0; a < 3; ++a)
        if (std::abs(sc / wp.scale_den * wp.scale_num * wp.D[a]) > 64)
          r.fail(path + ": a scaled warp leaves the coordinate range [-64, 64]");
  }
  if (c.contains("protected_face")) w.protected_mask = r.vertex_mask(c["protected_face"], 3, path + ".protected_face");
  if (c.contains("diagonal")) w.diagonal_mask = r.vertex_mask(c["diagonal"], 2, path + ".diagonal");
  return w;
}

}  // namespace

Scheme parse_scheme(const std::string& text, const std::string& where) {
  const Reader r{where};
  json j;
  try {
    j = json::parse(text);
  } catch (const json::parse_error& e) {
    r.fail(std::string("not JSON: ") + e.what());
  }
  if (!j.is_object()) r.fail("a scheme is a JSON object");
  r.only_keys(j, {"format", "name", "description", "rows", "grid", "stuffed", "whole_classes", "variants"}, "scheme");
  const std::string format = r.string(j, "format", "scheme");
  if (format != "certimesh-scheme/1" && format != "certimesh-scheme/2" && format != "certimesh-scheme/3")
    r.fail("format must be \"certimesh-scheme/1\", \"certimesh-scheme/2\" or \"certimesh-scheme/3\"");
  Scheme s;
  s.format = format.back() - '0';
  s.name = r.string(j, "name", "scheme");
  s.description = r.string(j, "description", "scheme");
  const json& rows = r.at(j, "rows", "scheme");
  if (rows.is_string() && rows.get<std::string>() == "table-3.1") {
    for (int i = 1; i <= 13; ++i) s.rows.push_back(i);
  } else if (rows.is_array() && !rows.empty()) {
    for (const auto& x : rows) s.rows.push_back(int(r.integer(x, "rows[]", 1, 13)));
  } else {
    r.fail("rows must be \"table-3.1\" or a non-empty list of Table 3.1 rows");
  }
  if (j.contains("grid")) {
    const auto f = j["grid"].is_string() ? stuffing::parse_grid_family(j["grid"].get<std::string>()) : std::nullopt;
    if (!f) r.fail("grid must be \"red-green\" or \"kuhn\"");
    s.grid = *f;
  }
  const json& st = r.at(j, "stuffed", "scheme");
  if (st.is_null()) {
    s.has_stuffed = false;
  } else {
    r.only_keys(st, {"grid", "stencils", "rules"}, "stuffed");
    if (r.string(st, "grid", "stuffed") != "bcc") r.fail("stuffed.grid: format 1 knows only \"bcc\"");
    if (r.string(st, "stencils", "stuffed") != "parity-rule") r.fail("stuffed.stencils: format 1 knows only \"parity-rule\" (the meshers' table)");
    s.stuffed_rules = parse_rules(r, r.at(st, "rules", "stuffed"), "stuffed.rules");
  }
  const json& wc = r.at(j, "whole_classes", "scheme");
  if (!wc.is_array()) r.fail("whole_classes must be a list");
  std::set<std::string> tags;
  for (size_t i = 0; i < wc.size(); ++i) {
    s.whole.push_back(parse_class(r, wc[i], "whole_classes[" + std::to_string(i) + "]", s.format));
    if (!tags.insert(s.whole.back().tag).second) r.fail("whole_classes: tag \"" + s.whole.back().tag + "\" used twice");
  }
  if (!s.has_stuffed && s.whole.empty()) r.fail("a scheme needs a stuffed part or whole classes");
  const json& vs = r.at(j, "variants", "scheme");
  if (!vs.is_array() || vs.empty()) r.fail("variants must be a non-empty list");
  std::set<std::string> names;
  for (size_t i = 0; i < vs.size(); ++i) {
    const std::string p = "variants[" + std::to_string(i) + "]";
    r.only_keys(vs[i], {"name", "extra-octants", "diagonal-octants", "red-target-neighbours-warp"}, p);
    SchemeVariant v;
    v.name = r.string(vs[i], "name", p);
    v.rules.extra_octants = r.boolean(vs[i], "extra-octants", p);
    v.rules.diagonal_octants = r.boolean(vs[i], "diagonal-octants", p);
    v.rules.red_target_neighbours_warp = r.boolean(vs[i], "red-target-neighbours-warp", p);
    if (!names.insert(v.name).second) r.fail(p + ": variant name \"" + v.name + "\" used twice");
    if (v.rules.red_target_neighbours_warp)
      for (const auto& w : s.whole)
        if (w.scale() != 1) r.fail(p + ": red-target-neighbours-warp cannot apply to class " + w.tag + ", which has alpha_scale warps");
    s.variants.push_back(v);
  }
  return s;
}

Scheme read_scheme(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw InputError(path + ": cannot open scheme file");
  std::stringstream ss;
  ss << in.rdbuf();
  return parse_scheme(ss.str(), path);
}

int WholeClass::scale() const {
  int l = 1;
  for (const auto& ws : warps)
    for (const Warp& w : ws) l = std::lcm(l, w.scale_den);
  if (cut)
    for (const CutEdge& e : edges) l = std::lcm(l, std::lcm(e.den[0], e.den[1]));
  return l;
}

RowSpec scheme_row_spec(const Scheme& s, int row) {
  RowSpec r = row_spec(row);
  r.rules = s.stuffed_rules;
  return r;
}

}  // namespace certimesh::cases
