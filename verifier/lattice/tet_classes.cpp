#include "verifier/lattice/tet_classes.hpp"

#include <algorithm>

namespace certimesh::verifier::lattice {

void TetClassifier::add(const Tet& t) { ++orbits_[sym_->canonical(t)]; }

bool table_order_less(const TetFacts& a, const TetFacts& b) {
  // Smaller minimum angle = larger cosine.
  if (const int c = compare_cos(a.cos_min_dihedral(), b.cos_min_dihedral()); c != 0) return c > 0;
  if (const int c = compare_cos(a.cos_max_dihedral(), b.cos_max_dihedral()); c != 0) return c < 0;
  return a.radius_edge2 < b.radius_edge2;
}

std::vector<TetClass> TetClassifier::classes() const {
  std::map<std::array<i128, 6>, TetClass> by_key;
  for (const auto& [canon, n] : orbits_) {
    TetClass& c = by_key[congruence_key(canon)];
    if (c.orbits.empty()) {
      c.key = congruence_key(canon);
      const Tet ex = sym_->presentable(canon);
      c.facts = tet_facts(ex, circumsphere(ex));
    }
    c.orbits.push_back(TetOrbit{canon, sym_->presentable(canon), n});
    c.members += n;
  }
  std::vector<TetClass> out;
  for (auto& [k, c] : by_key) out.push_back(std::move(c));
  std::stable_sort(out.begin(), out.end(), [](const TetClass& a, const TetClass& b) { return table_order_less(a.facts, b.facts); });
  return out;
}

}  // namespace certimesh::verifier::lattice
