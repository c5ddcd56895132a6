// Test support for the parallel layer: work items whose costs differ by orders of
// magnitude, like the proofs' subproblems.
#pragma once
#include <cmath>
#include <cstdint>

namespace certimesh::test {

// About 10^((i mod 7) / 2) sine evaluations; a value that depends on every one of them.
inline double uneven_item(int64_t i) {
  double s = 0;
  const int64_t reps = int64_t(std::pow(10.0, double(i % 7) / 2));
  for (int64_t k = 0; k < reps; ++k) s += std::sin(double(i + k));
  return s;
}

}  // namespace certimesh::test
