// Where `stuff --graded-surface` finds its default scheme for its grid family
// (cases/schemes/surface-graded.json, the best scheme found, for Kuhn; red-green-local-size-cut.json for red-green)
// when --scheme names none: beside an installed `certimesh` (BINDIR/../share/certimesh/schemes,
// installed by the top-level CMakeLists.txt), else in the source tree this binary was built
// from. The source path is compiled into default_scheme.cpp alone, so that no other object of
// the program depends on where the checkout lies.
#pragma once
#include <string>

namespace certimesh::app {

// The path of the committed scheme `file` (e.g. "surface-graded.json"): the installed copy if
// it exists, else the source tree's (which may be gone; reading it then fails with the scheme
// reader's one line).
std::string default_surface_scheme(const std::string& file);

}  // namespace certimesh::app
