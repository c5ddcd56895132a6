// The Stencil section (FORMAT.md): the stencil table the proof enumerated, checked three
// ways: its fingerprint recomputed here (FNV-1a, the checker's own code) equals the one
// recorded; every entry equals the table the mesher builds (meshers/stuffing/stencil_table.cpp,
// compiled into the checker: the one source both share); the BCC orientation offsets equal
// the mesher's.
#pragma once
#include <array>
#include <cstdint>
#include <string_view>

namespace certimesh::check {

struct StencilTet {
  std::array<uint8_t, 4> ref{};  // 0..3 BCC vertices, 4..9 the cut on tetrahedron edge ref − 4
  uint8_t surface = 0;           // bit f: the face opposite vertex f lies on the zero-surface
};
struct StencilEntry {
  uint8_t count = 0;
  bool quadruple_zero = false;
  std::array<StencilTet, 3> tet{};
};
struct Stencil {
  uint64_t fingerprint = 0;
  std::array<std::array<std::array<int64_t, 3>, 4>, 12> offset{};  // BCC orientation o: vertex k
  std::array<StencilEntry, 12 * 81> entry{};
  const StencilEntry& at(int o, int pattern) const { return entry[size_t(o * 81 + pattern)]; }
};

// Parses and checks the section; throws Rejection("stencil table", ...) on any difference.
Stencil read_stencil(std::string_view body);

}  // namespace certimesh::check
