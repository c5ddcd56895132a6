// Error types shared by every room. The CLI maps InputError to exit code 2 with the
// message on one line of stderr; anything else escaping is a bug.
#pragma once
#include <stdexcept>
#include <string>

namespace certimesh {

// Bad usage or bad input (a malformed file, an out-of-range parameter, NaN from a cut
// function, an unwritable path). The message says what and where.
struct InputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace certimesh
