// A point's row proof as it travels from the rank that ran it to the others
// (parallel/codec.hpp), field by field: under mpirun the α search proves each final point
// whole on one rank (search.cpp) and every rank receives every result.
#pragma once
#include <map>
#include <string>

#include "parallel/codec.hpp"
#include "verifier/table32_prover.hpp"

namespace certimesh::cases {

inline void encode(parallel::ByteWriter& w, const TetCase& c) {
  using parallel::encode;
  encode(w, c.orientation);
  encode(w, c.pattern);
  encode(w, c.tet);
  encode(w, c.v);
  encode(w, c.surface_faces);
  encode(w, c.graded_class);
  encode(w, c.class_tag);
}
inline void decode(parallel::ByteReader& r, TetCase& c) {
  using parallel::decode;
  decode(r, c.orientation);
  decode(r, c.pattern);
  decode(r, c.tet);
  decode(r, c.v);
  decode(r, c.surface_faces);
  decode(r, c.graded_class);
  decode(r, c.class_tag);
}

}  // namespace certimesh::cases

namespace certimesh::verifier {

namespace row_result_codec {
inline void encode_counts(parallel::ByteWriter& w, const std::map<std::string, int64_t>& m) {
  parallel::encode(w, uint64_t(m.size()));
  for (const auto& [k, v] : m) {
    parallel::encode(w, k);
    parallel::encode(w, v);
  }
}
inline void decode_counts(parallel::ByteReader& r, std::map<std::string, int64_t>& m) {
  m.clear();
  for (uint64_t n = r.count(sizeof(uint64_t) + sizeof(int64_t)); n > 0; --n) {
    std::string k;
    int64_t v = 0;
    parallel::decode(r, k);
    parallel::decode(r, v);
    m.emplace(std::move(k), v);
  }
}
}  // namespace row_result_codec

inline void encode(parallel::ByteWriter& w, const ColumnResult& c) {
  using parallel::encode;
  encode(w, c.bounded);
  encode(w, c.bound);
  encode(w, c.witness);
  encode(w, c.witness_enclosure);
  encode(w, c.case_id);
  encode(w, c.angle);
  encode(w, c.lambda);
  encode(w, c.problem);
  encode(w, c.witness_problem);
  cases::encode(w, c.witness_case);
  encode(w, c.boxes);
  encode(w, c.problems);
  encode(w, c.tolerance_met);
}
inline void decode(parallel::ByteReader& r, ColumnResult& c) {
  using parallel::decode;
  decode(r, c.bounded);
  decode(r, c.bound);
  decode(r, c.witness);
  decode(r, c.witness_enclosure);
  decode(r, c.case_id);
  decode(r, c.angle);
  decode(r, c.lambda);
  decode(r, c.problem);
  decode(r, c.witness_problem);
  cases::decode(r, c.witness_case);
  decode(r, c.boxes);
  decode(r, c.problems);
  decode(r, c.tolerance_met);
}

inline void encode(parallel::ByteWriter& w, const RowResult& x) {
  using parallel::encode;
  encode(w, x.row);
  encode(w, x.spec);
  encode(w, x.column);
  // The safety decision field by field (its own codec is private to table32_prover.cpp).
  encode(w, x.safety.safe);
  encode(w, x.safety.approaches_degenerate);
  encode(w, x.safety.witness);
  encode(w, x.safety.checked);
  encode(w, x.case_fingerprint);
  row_result_codec::encode_counts(w, x.per_class);
  row_result_codec::encode_counts(w, x.removed_by_rule);
  encode(w, x.cases);
  encode(w, x.dihedral_problems);
  encode(w, x.plane_problems);
  encode(w, x.degenerate_cases);
  encode(w, x.degenerate_example);
  encode(w, x.seconds);
}
inline void decode(parallel::ByteReader& r, RowResult& x) {
  using parallel::decode;
  decode(r, x.row);
  decode(r, x.spec);
  decode(r, x.column);
  decode(r, x.safety.safe);
  decode(r, x.safety.approaches_degenerate);
  decode(r, x.safety.witness);
  decode(r, x.safety.checked);
  decode(r, x.case_fingerprint);
  row_result_codec::decode_counts(r, x.per_class);
  row_result_codec::decode_counts(r, x.removed_by_rule);
  decode(r, x.cases);
  decode(r, x.dihedral_problems);
  decode(r, x.plane_problems);
  decode(r, x.degenerate_cases);
  decode(r, x.degenerate_example);
  decode(r, x.seconds);
}

}  // namespace certimesh::verifier
