// Do dyadic boxes tile the unit box exactly? A leaf region is, per dimension, the interval
// [k·2^−d, (k+1)·2^−d] (0 ≤ k < 2^d); a dimension the problem does not use is absent.
// Decided with exact integers by rebuilding the bisection tree: a node is split in the
// dimensions every leaf below it is finer in, each of its 2^s children must hold a leaf, and
// a leaf equal to its node must be alone there; no common finer dimension under a node with
// several leaves is an overlap.
// This accepts exactly the tilings a bisection tree produces (every branch and bound's).
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace certimesh::check {

struct DyadicBox {
  std::array<uint8_t, 3> depth{};
  std::array<uint64_t, 3> index{};
};

// nullopt: the boxes tile [0, 1]^dims; else the first defect (gap, overlap, or a box
// outside the unit box).
std::optional<std::string> tiling_defect(const std::vector<DyadicBox>& boxes, int dims);

}  // namespace certimesh::check
