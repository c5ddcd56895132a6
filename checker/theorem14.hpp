// Checking one Theorem14Case section (FORMAT.md).
#pragma once
#include <cstdint>
#include <string>
#include <string_view>

#include "checker/failures.hpp"

namespace certimesh::check {

struct Theorem14Report {
  int id = 0;
  int64_t leaves = 0;
  std::string summary;
};
Theorem14Report check_theorem14_case(std::string_view body, int threads, Failures& fail);

}  // namespace certimesh::check
