#include "checker/stencil.hpp"

#include <cstdio>
#include <string>

#include "checker/reader.hpp"
#include "meshers/stuffing/stencil_table.hpp"

namespace certimesh::check {
namespace {

std::string hex(uint64_t v) {
  char b[17];
  std::snprintf(b, sizeof b, "%016llx", (unsigned long long)v);
  return b;
}

// FNV-1a over (entry index, count, quadruple-zero flag, each tetrahedron's references and
// surface mask), as FORMAT.md defines the table's fingerprint.
uint64_t fingerprint(const Stencil& s) {
  uint64_t h = 1469598103934665603ull;
  const auto mix = [&](uint64_t v) {
    h ^= v;
    h *= 1099511628211ull;
  };
  for (int i = 0; i < 12 * 81; ++i) {
    const StencilEntry& e = s.entry[size_t(i)];
    mix(uint64_t(i));
    mix(e.count);
    mix(e.quadruple_zero ? 1 : 0);
    for (int t = 0; t < e.count; ++t) {
      for (uint8_t r : e.tet[t].ref) mix(r);
      mix(e.tet[t].surface);
    }
  }
  return h;
}

}  // namespace

Stencil read_stencil(std::string_view body) {
  ByteReader r(body, "stencil section");
  Stencil s;
  s.fingerprint = r.u64();
  for (auto& o : s.offset)
    for (auto& v : o)
      for (auto& c : v) c = r.i8();
  for (auto& e : s.entry) {
    e.count = r.u8();
    e.quadruple_zero = r.u8() != 0;
    if (e.count > 3) r.fail("a stencil entry with more than three tetrahedra");
    for (int t = 0; t < e.count; ++t) {
      for (auto& x : e.tet[t].ref) {
        x = r.u8();
        if (x > 9) r.fail("a stencil reference beyond 9");
      }
      e.tet[t].surface = r.u8();
    }
  }
  if (!r.done()) r.fail("trailing bytes");
  const uint64_t f = fingerprint(s);
  if (f != s.fingerprint)
    throw Rejection("stencil table", "the table's fingerprint is " + hex(f) + ", the certificate records " + hex(s.fingerprint) + ": the table was altered");
  // The mesher's table, built from its source here.
  const stuffing::StencilTable& m = stuffing::StencilTable::standard();
  for (int o = 0; o < 12; ++o)
    for (int k = 0; k < 4; ++k)
      for (int i = 0; i < 3; ++i)
        if (s.offset[o][k][i] != bcc::kOrientations[o].offset[k][i])
          throw Rejection("stencil table", "BCC orientation " + std::to_string(o) + " vertex " + std::to_string(k) + " differs from the mesher's");
  for (int o = 0; o < 12; ++o)
    for (int p = 0; p < 81; ++p) {
      const StencilEntry& e = s.at(o, p);
      const stuffing::StencilEntry& me = m.entry(o, p);
      bool same = e.count == me.count && e.quadruple_zero == me.quadruple_zero;
      for (int t = 0; t < e.count && same; ++t) same = e.tet[t].ref == me.tets[t].ref && e.tet[t].surface == me.tets[t].surface_faces;
      if (!same)
        throw Rejection("stencil table", "entry (orientation " + std::to_string(o) + ", pattern " + std::to_string(p) +
                                             ") differs from the mesher's stencil table (fingerprint " + m.fingerprint_hex() + ")");
    }
  return s;
}

}  // namespace certimesh::check
