// The points file of `certimesh refine --points`: the input vertices of lattice refinement's
// Algorithm 3, one "x y z" per line.
#pragma once
#include <string>
#include <vector>

#include "geometry/vec3.hpp"

namespace certimesh {

// Reads "x y z" per line; '#' starts a comment; blank lines ignored. Throws InputError
// naming file:line on malformed lines, NaN/inf coordinates, or a missing file.
std::vector<Vec3d> read_points_file(const std::string& path);

}  // namespace certimesh
