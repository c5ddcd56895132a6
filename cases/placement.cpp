#include "cases/placement.hpp"

namespace certimesh::cases {

std::string Placement::label() const {
  switch (kind) {
    case PlacementKind::Plus:
      return "+";
    case PlacementKind::Cut:
      return "cut";
    case PlacementKind::Zero: {
      std::string s = "0:(" + std::to_string(seg.D.x) + "," + std::to_string(seg.D.y) + "," + std::to_string(seg.D.z) + ")";
      if (seg.lo == AlphaAffine{0, 0} && seg.hi == AlphaAffine{0, 0}) return "0:fixed";
      if (seg.lo == AlphaAffine{0, 0}) s += ">";
      else if (seg.hi == AlphaAffine{0, 0}) s += "<";
      return s;
    }
  }
  return "?";
}

}  // namespace certimesh::cases
