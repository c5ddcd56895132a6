#include "verifier/stencil_search.hpp"

#include <algorithm>
#include <map>

#include "cases/class_stencils.hpp"

namespace certimesh::verifier {
namespace {

// min(min dihedral, 180° − max dihedral) over the rows; −1 where a case can become flat.
double score(const cases::WholeClass& wc, size_t stencil, size_t alt, const std::vector<std::pair<int, cases::RowSpec>>& rows, const ProveOptions& o) {
  double worst = 180;
  for (const auto& [n, spec] : rows) {
    const RowResult r = prove_enumeration(n, spec, cases::enumerate_alternative_cases(wc, spec, stencil, alt), o);
    const ColumnResult &lo = r.column[int(Column::MinDihedral)], &hi = r.column[int(Column::MaxDihedral)];
    if (!lo.bounded || !hi.bounded || r.degenerate_cases > 0) return -1;
    worst = std::min({worst, lo.bound, 180 - hi.bound});
  }
  return worst;
}

}  // namespace

cases::Scheme search_stencils(const cases::Scheme& s, const std::vector<std::pair<int, cases::RowSpec>>& rows, const ProveOptions& o,
                              std::vector<StencilSearchEntry>* log) {
  cases::Scheme out = s;
  for (auto& wc : out.whole) {
    if (!wc.cut) continue;
    for (size_t i = 0; i < wc.stencils.size(); ++i) {
      auto& st = wc.stencils[i];
      StencilSearchEntry e{wc.tag, st.pattern, int(st.triangulations.size()), 0, 180, -1};
      std::map<std::string, std::pair<double, size_t>> best;  // diagonal group (one char a face) → (score, alternative)
      for (size_t a = 0; a < st.triangulations.size(); ++a) {
        const auto d = cases::face_diagonals(st.pattern, st.triangulations[a]);
        const std::string key(d.begin(), d.end());
        const double sc = st.triangulations.size() == 1 ? 180 : score(wc, i, a, rows, o);
        e.best = std::max(e.best, sc);
        const auto it = best.find(key);
        if (it == best.end() || sc > it->second.first) best[key] = {sc, a};
      }
      std::vector<cases::StencilTets> kept;
      for (size_t a = 0; a < st.triangulations.size(); ++a)
        for (const auto& [key, v] : best)
          if (v.second == a) {
            kept.push_back(st.triangulations[a]);
            e.worst_kept = std::min(e.worst_kept, v.first);
          }
      st.triangulations = kept;
      e.kept = int(kept.size());
      if (log) log->push_back(e);
    }
  }
  return out;
}

}  // namespace certimesh::verifier
