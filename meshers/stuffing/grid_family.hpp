// The background grid families of the surface-graded mesher (issue 17, `stuff --graded-surface
// --grid`): the same stuffer (warping, class map, edge thresholds, clamp, stencils) runs on
// either; only the grid and the scheme whose classes it uses differ. Its own file, below the
// mesher, because a scheme (cases/scheme.hpp: which grid its classes are of) and a lattice
// configuration (meshers/domains/lattice_config.hpp: which grid it lives on) record it too.
#pragma once
#include <optional>
#include <string>

namespace certimesh::stuffing {

enum class GridFamily { RedGreen, Kuhn };

// "red-green" / "kuhn".
const char* grid_family_name(GridFamily f);
// The family of a name, or nullopt (callers say where the name came from).
std::optional<GridFamily> parse_grid_family(const std::string& name);
// The family of a --grid value; InputError on any other name.
GridFamily grid_family(const std::string& name);

}  // namespace certimesh::stuffing
