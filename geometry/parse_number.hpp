// Strict parsing of one number from a user's text (a CLI option's value, a file's token).
#pragma once
#include <optional>
#include <stdexcept>
#include <string>

namespace certimesh {

// The number `s` spells when the whole of `s` is one number in std::stod's syntax (leading
// blanks allowed, nothing after it); std::nullopt otherwise — never an exception. "inf" and
// "nan" parse: a caller that needs a finite value checks std::isfinite and says so.
inline std::optional<double> parse_double(const std::string& s) {
  size_t used = 0;
  double v = 0;
  try {
    v = std::stod(s, &used);
  } catch (const std::exception&) {
    return std::nullopt;
  }
  if (used != s.size()) return std::nullopt;
  return v;
}

}  // namespace certimesh
