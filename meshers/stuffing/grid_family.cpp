#include "meshers/stuffing/grid_family.hpp"

#include "geometry/errors.hpp"

namespace certimesh::stuffing {

const char* grid_family_name(GridFamily f) { return f == GridFamily::Kuhn ? "kuhn" : "red-green"; }

std::optional<GridFamily> parse_grid_family(const std::string& name) {
  if (name == "red-green") return GridFamily::RedGreen;
  if (name == "kuhn") return GridFamily::Kuhn;
  return std::nullopt;
}

GridFamily grid_family(const std::string& name) {
  const auto f = parse_grid_family(name);
  if (!f) throw InputError("--grid must be red-green or kuhn, got '" + name + "'");
  return *f;
}

}  // namespace certimesh::stuffing
