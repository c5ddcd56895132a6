// A screening proof's result as it travels from the rank that computed it to the others
// (parallel/codec.hpp): the α search shares its screens over the ranks, and every rank
// then continues the search from the same results, field by field.
#pragma once
#include <type_traits>

#include "parallel/codec.hpp"
#include "verifier/alpha/column_prover.hpp"

namespace certimesh::verifier::alpha {

static_assert(std::is_trivially_copyable_v<AngleProblem> && std::is_trivially_copyable_v<cases::Segment>, "copied as their bytes");

inline void encode(parallel::ByteWriter& w, const AngleWitness& x) {
  parallel::encode(w, x.problem);
  parallel::encode(w, x.lambda);
  parallel::encode(w, x.part);
  parallel::encode(w, x.case_id);
  parallel::encode(w, x.found_at);
  parallel::encode(w, x.found_angle);
}
inline void decode(parallel::ByteReader& r, AngleWitness& x) {
  parallel::decode(r, x.problem);
  parallel::decode(r, x.lambda);
  parallel::decode(r, x.part);
  parallel::decode(r, x.case_id);
  parallel::decode(r, x.found_at);
  parallel::decode(r, x.found_angle);
}

inline void encode(parallel::ByteWriter& w, const FlatWitness& x) {
  parallel::encode(w, x.vertex);
  parallel::encode(w, x.what);
}
inline void decode(parallel::ByteReader& r, FlatWitness& x) {
  parallel::decode(r, x.vertex);
  parallel::decode(r, x.what);
}

inline void encode(parallel::ByteWriter& w, const ColumnProof& x) {
  using parallel::encode;
  encode(w, x.column);
  encode(w, x.bounded);
  encode(w, x.bound);
  encode(w, x.tolerance_met);
  encode(w, x.witness);
  encode(w, x.witness_alpha);
  encode(w, x.witness_enclosure);
  encode(w, x.near);
  encode(w, x.flat);
  encode(w, x.boxes);
  encode(w, x.problems);
}
inline void decode(parallel::ByteReader& r, ColumnProof& x) {
  using parallel::decode;
  decode(r, x.column);
  decode(r, x.bounded);
  decode(r, x.bound);
  decode(r, x.tolerance_met);
  decode(r, x.witness);
  decode(r, x.witness_alpha);
  decode(r, x.witness_enclosure);
  decode(r, x.near);
  decode(r, x.flat);
  decode(r, x.boxes);
  decode(r, x.problems);
}

}  // namespace certimesh::verifier::alpha
