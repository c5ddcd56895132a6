#include "verifier/alpha/alpha_box.hpp"

#include <charconv>

namespace certimesh::verifier::alpha {

std::string shortest(double v) {
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string AlphaBox::str() const {
  std::string s = "[";
  s.append(shortest(lo[0])).append(", ").append(shortest(hi[0])).append("] x [");
  s.append(shortest(lo[1])).append(", ").append(shortest(hi[1])).append("]");
  return s;
}

}  // namespace certimesh::verifier::alpha
