#include "verifier/scheme_prover.hpp"

#include <chrono>

#include "verifier/graded_prover.hpp"

namespace certimesh::verifier {

SchemeRowResult prove_scheme_row(const cases::Scheme& s, int row_number, const cases::RowSpec& spec, const ProveOptions& o) {
  const auto t0 = std::chrono::steady_clock::now();
  SchemeRowResult r;
  r.row = row_number;
  r.spec = spec;
  r.has_stuffed = s.has_stuffed;
  if (s.has_stuffed) r.stuffed = prove_row(row_number, spec, stuffing::StencilTable::standard(), o);
  for (const auto& sv : s.variants) {
    SchemeVariantResult v;
    v.name = sv.name;
    v.rules = sv.rules;
    v.has_whole = !s.whole.empty();
    if (v.has_whole) v.whole = prove_enumeration(row_number, spec, cases::enumerate_whole_cases(s, spec, sv.rules), o);
    for (int c = 0; c < kColumns; ++c) {
      if (!s.has_stuffed) {
        v.combined[c] = v.whole.column[c];
        v.from_whole[c] = true;
      } else if (!v.has_whole) {
        v.combined[c] = r.stuffed.column[c];
      } else {
        v.combined[c] = worse_column(r.stuffed.column[c], v.whole.column[c], c % 2 == 0, &v.from_whole[c]);
      }
    }
    v.safe = (!s.has_stuffed || r.stuffed.safety.safe) && (!v.has_whole || v.whole.degenerate_cases == 0);
    r.variants.push_back(std::move(v));
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

}  // namespace certimesh::verifier
