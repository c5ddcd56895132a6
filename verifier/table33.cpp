#include "verifier/table33.hpp"

#include <algorithm>

#include "cases/graded_cases.hpp"
#include "geometry/tet_measures.hpp"
#include "verifier/angle_bnb.hpp"
#include "verifier/interval/mpfr_interval.hpp"

namespace certimesh::verifier {
namespace {

cases::Segment point(const Vec3i& p) {
  cases::Segment s;
  s.P = p;
  return s;
}

KindQuality measure(const std::string& kind, const std::string& tag, const std::array<Vec3i, 4>& v) {
  KindQuality q;
  q.kind = kind;
  q.tag = tag;
  const cases::RowSpec any = cases::row_spec(3);  // unused: every segment is a point
  for (int e = 0; e < 6; ++e) {
    AngleProblem p;
    p.kind = AngleKind::Dihedral;
    for (int k = 0; k < 4; ++k) p.seg[size_t(k)] = point(v[size_t(kTetEdges[e][k])]);
    q.dihedral_deg[size_t(e)] = angle_at(p, any, {0, 0, 0}, 128);
  }
  std::sort(q.dihedral_deg.begin(), q.dihedral_deg.end());
  MpfrInterval::PrecisionScope prec(128);
  std::array<Vec3<MpfrInterval>, 4> m;
  for (int k = 0; k < 4; ++k) m[size_t(k)] = {MpfrInterval(long(v[size_t(k)].x)), MpfrInterval(long(v[size_t(k)].y)), MpfrInterval(long(v[size_t(k)].z))};
  const MpfrInterval r = radius_edge_ratio(m[0], m[1], m[2], m[3]);
  q.radius_edge = {r.lower(), r.upper()};
  return q;
}

}  // namespace

std::vector<KindQuality> table33() {
  std::vector<KindQuality> out;
  const auto& o = bcc::kOrientations[0].offset;
  out.push_back(measure("BCC", "leaf", {o[0], o[1], o[2], o[3]}));
  for (auto kind : {cases::GradedKind::Bisected, cases::GradedKind::Quadrisected, cases::GradedKind::HalfPyramid})
    for (const auto& g : cases::graded_classes())
      if (g.kind == kind) {
        out.push_back(measure(cases::graded_kind_name(kind), g.tag, g.v));
        break;
      }
  return out;
}

}  // namespace certimesh::verifier
