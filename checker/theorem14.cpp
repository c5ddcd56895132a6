#include "checker/theorem14.hpp"

#include "checker/reader.hpp"

namespace certimesh::check {

Theorem14Report check_theorem14_case(std::string_view, int, Failures&) {
  throw Rejection("payload structure", "Theorem 14 sections are not supported yet");
}

}  // namespace certimesh::check
