// certimesh-cert-mutate KIND IN OUT: writes a copy of the certificate IN with one mutation,
// for the tests that show the checker rejects it, each by the check that should catch it
// (reports/trust.md). Semantic mutations are re-sealed (a fresh SHA-256), so that only the
// check they target can catch them; bit-flip and truncated are not.
//   bound          a claimed bound made 1e-6° stronger (min raised, max lowered)
//   leaf-deleted   one leaf of a branch and bound removed
//   leaf-shrunk    one leaf's box halved in its first dimension
//   case-dropped   the last case removed from the case list
//   stencil        a stencil tetrahedron altered (two references exchanged)
//   test-swapped   a threshold-sign leaf recorded as trivially true
//   alpha          the proof's α_long moved by 0.01 (a certificate of another α)
//   truncated      the file cut to three quarters
//   bit-flip       one bit of the compressed payload flipped
// Theorem 14 certificates (the first Theorem14Case section):
//   t14-bound      the claimed infimum of the dihedral angles raised by 1e-6°
//   t14-leaf-bound the first leaf of the min-dihedral search claims max cot θ ≤ −1 (θ ≥ 135°)
//   t14-star       the last star tetrahedron's first two vertices exchanged (inside out)
// Locates the fields with the checker's own parser (checker/angle_proof.hpp) on the first
// AngleProof section. Exit 0 done, 2 bad usage or no such field.
#include <cstdio>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>

#include "checker/angle_proof.hpp"
#include "checker/reader.hpp"
#include "checker/stencil.hpp"
#include "verifier/certificate/byte_writer.hpp"
#include "verifier/certificate/container.hpp"

namespace {

using namespace certimesh;

[[noreturn]] void die(const std::string& why) {
  std::fprintf(stderr, "certimesh-cert-mutate: %s\n", why.c_str());
  std::exit(2);
}

std::string varint(uint64_t v) {
  verifier::certificate::ByteWriter w;
  w.varint(v);
  return w.take();
}

void put_f64(std::string& s, size_t at, double v) {
  verifier::certificate::ByteWriter w;
  w.f64(v);
  s.replace(at, 8, w.data());
}

// Edits one AngleProof section body; the others are kept.
std::string mutate_proof(const std::string& kind, std::string body, const check::Stencil& st) {
  check::ProofLocator loc;
  loc.structure_only = true;
  check::Failures unused;
  check::check_angle_proof(body, st, 1, unused, &loc);
  if (kind == "alpha") {
    double a;
    std::memcpy(&a, body.data() + loc.alpha_long, 8);
    put_f64(body, loc.alpha_long, a + 0.01);
    return body;
  }
  if (kind == "bound") {
    for (int c = 0; c < 6; ++c) {
      if (loc.column_status[size_t(c)] != 0) continue;
      double b;
      std::memcpy(&b, body.data() + loc.column_bound[size_t(c)], 8);
      put_f64(body, loc.column_bound[size_t(c)], c % 2 == 0 ? b + 1e-6 : b - 1e-6);
      std::printf("column %d: bound %.17g -> %.17g\n", c, b, c % 2 == 0 ? b + 1e-6 : b - 1e-6);
      return body;
    }
    die("no bounded column");
  }
  if (kind == "case-dropped") {
    // The last case and its representative entry (a relative offset: the others keep theirs).
    uint64_t n = 0;
    check::ByteReader r(std::string_view(body).substr(loc.case_count), "count");
    n = r.varint();
    body.erase(loc.last_map, loc.last_map_len);
    body.erase(loc.last_case, loc.case_record);
    body.replace(loc.case_count, loc.case_count_len, varint(n - 1));
    return body;
  }
  if (loc.block_column < 0) die("no leaf block with three leaves");
  const auto& leaves = loc.block_leaves;
  if (kind == "test-swapped") {
    for (size_t i = 0; i < leaves.size(); ++i)
      if ((loc.block_heads[i] & 15) == 0) {
        body[leaves[i].first] = char((loc.block_heads[i] & ~15) | 1);
        return body;
      }
    die("no threshold-sign leaf");
  }
  if (kind == "leaf-deleted") {
    // A leaf that repeats the previous bound, so that the next leaf's bound is unchanged.
    for (size_t i = leaves.size(); i-- > 1;)
      if (loc.block_heads[i] & 0x10) {
        body.erase(leaves[i].first, leaves[i].second);
        body.replace(loc.block_count, loc.block_count_len, varint(leaves.size() - 1));
        return body;
      }
    die("no leaf repeating its bound");
  }
  if (kind == "leaf-shrunk") {
    // Leaf 0, first dimension: depth + 1, the lower half of its interval.
    const check::AngleLeaf& l = loc.block_leaf_data[0];
    verifier::certificate::ByteWriter w;
    w.u8(loc.block_heads[0]);
    for (int j = 0; j < loc.block_dims; ++j) {
      w.varint(l.depth[j] + (j == 0 ? 1 : 0));
      w.varint(j == 0 ? 2 * l.index[j] : l.index[j]);
    }
    for (int j = 0; j < l.pins; ++j) w.u8(l.pin[j]);
    if (!(loc.block_heads[0] & 0x10)) w.f64(l.bound);
    body.replace(leaves[0].first, leaves[0].second, w.data());
    return body;
  }
  die("unknown mutation " + kind);
}

// Edits one Theorem14Case section body (FORMAT.md).
std::string mutate_theorem14(const std::string& kind, std::string body) {
  check::ByteReader r(body, "Theorem 14 section");
  r.u8();
  for (int i = 0; i < 6; ++i) r.f64();
  const uint64_t n = r.varint();
  if (n == 0) die("no star tetrahedron");
  const size_t star = r.offset();
  if (kind == "t14-bound") {
    // The claims end the body: 6 f64, 2 u8, two varints that are 0 (one byte each).
    if (body.size() < 52 || body[body.size() - 1] != 0 || body[body.size() - 2] != 0) die("unexpected Theorem 14 claims");
    const size_t at = body.size() - 52;
    double b;
    std::memcpy(&b, body.data() + at, 8);
    put_f64(body, at, b + 1e-6);
    std::printf("claimed infimum %.17g -> %.17g\n", b, b + 1e-6);
    return body;
  }
  if (kind == "t14-star") {
    const size_t last = star + 9 * (n - 1);
    for (int c = 0; c < 3; ++c) std::swap(body[last + size_t(c)], body[last + 3 + size_t(c)]);
    return body;
  }
  r.bytes(9 * n);
  if (r.varint() == 0) die("no leaf in the min-dihedral search");
  r.varint(), r.u8();
  for (int i = 0; i < 6; ++i) r.varint();
  const size_t at = r.offset();
  const double b = r.f64();
  put_f64(body, at, -1.0);
  std::printf("leaf 0: bound %.17g -> -1\n", b);
  return body;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 4) die("usage: certimesh-cert-mutate KIND IN OUT");
  const std::string kind = argv[1];
  std::ifstream in(argv[2], std::ios::binary);
  if (!in) die(std::string(argv[2]) + ": cannot open");
  std::stringstream ss;
  ss << in.rdbuf();
  std::string file = ss.str();
  if (kind == "truncated") {
    file.resize(file.size() * 3 / 4);
  } else if (kind == "bit-flip") {
    file[64 + (file.size() - 64) / 2] ^= 0x10;
  } else {
    const check::Container c = check::unseal(file);
    const auto secs = check::sections(c.payload);
    verifier::certificate::ByteWriter out;
    std::optional<check::Stencil> st;
    bool done = false;
    for (const auto& s : secs) {
      std::string body(s.body);
      if (s.tag == 2) {
        st = check::read_stencil(s.body);
        if (kind == "stencil") {
          // The first stencil tetrahedron: exchange two references (it turns inside out).
          size_t at = 8 + 12 * 4 * 3;
          while (uint8_t(body[at]) == 0) at += 2;
          std::swap(body[at + 2 + 2], body[at + 2 + 3]);
          done = true;
        }
      } else if (s.tag == 3 && !done && kind != "stencil") {
        body = mutate_proof(kind, body, *st);
        done = true;
      } else if (s.tag == 6 && !done && kind.rfind("t14-", 0) == 0) {
        body = mutate_theorem14(kind, body);
        done = true;
      }
      out.section(s.tag, body);
    }
    if (!done) die("nothing to mutate");
    file = verifier::certificate::seal(verifier::certificate::Kind(uint8_t(c.kind)), out.data(),
                                       verifier::certificate::Codec(c.codec));
  }
  std::ofstream o(argv[3], std::ios::binary);
  o.write(file.data(), std::streamsize(file.size()));
  return o ? 0 : 2;
}
