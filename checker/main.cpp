// certimesh-check FILE [--threads N]: re-checks a certimesh proof certificate (FORMAT.md)
// with its own code: it reads the stencil table's source as the mesher's, derives the cases
// itself, verifies every isometry, the exact tiling of every branch and bound and every
// leaf's test in Arb ball arithmetic. Exit 0: accepted; 1: rejected (the first failures
// named); 2: bad usage or not a certificate.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <map>
#include <optional>
#include <set>
#include <sstream>
#include <string>

#include "checker/angle_proof.hpp"
#include "checker/enumerate.hpp"
#include "checker/parallel.hpp"
#include "checker/reader.hpp"
#include "checker/stencil.hpp"
#include "checker/theorem14.hpp"

namespace certimesh::check {
namespace {

std::string fixed4(double x, bool down) {
  // Outward to 4 decimals (exactly: x·10^4 floored or ceiled in long double is exact enough
  // for printing; the claims are compared as doubles above).
  const long double q = down ? std::floor((long double)x * 10000.0L) : std::ceil((long double)x * 10000.0L);
  char b[40];
  std::snprintf(b, sizeof b, "%.4Lf", q / 10000.0L);
  return b;
}

std::vector<int> parse_rows(const std::string& s) {
  std::vector<int> rows;
  std::stringstream ss(s);
  std::string item;
  while (std::getline(ss, item, ',')) rows.push_back(std::stoi(item));
  return rows;
}

struct Totals {
  int64_t cases = 0, representatives = 0, solved = 0, maps = 0, pins = 0;
  int64_t t14_leaves = 0, t14_exact = 0, t14_split = 0;  // Theorem 14: leaves, exact Q(√6) checks, the checker's own sub-boxes
  std::array<int64_t, 4> leaves{};
};

int run(const std::string& path, int threads) {
  const auto t0 = std::chrono::steady_clock::now();
  Failures fail;
  Container c;
  try {
    c = open_certificate(path);
  } catch (const Rejection& e) {
    std::printf("certimesh-check: %s\nREJECTED by the %s check: %s\n", path.c_str(), e.check.c_str(), e.what());
    return 1;
  }
  std::printf("certimesh-check: %s\n  %s certificate, format %d, %llu bytes (%s, %llu bytes uncompressed), SHA-256 %s: sealed content intact\n", path.c_str(),
              kind_name(c.kind), int(c.version), (unsigned long long)c.file_bytes, c.codec == 1 ? "zstd" : "zlib", (unsigned long long)c.payload.size(),
              c.sha256_hex.c_str());
  Totals tot;
  try {
    const std::vector<Section> secs = sections(c.payload);
    std::map<std::string, std::string> meta;
    std::optional<Stencil> stencil;
    std::map<std::pair<int, int>, AngleProofReport> proofs;  // (row, graded rules or −1)
    std::map<int, bool> safety_claims;
    std::vector<std::string> graded_combined;
    int t14_cases = 0;
    for (const Section& s : secs) {
      switch (s.tag) {
        case 1: {
          ByteReader r(s.body, "meta section");
          const uint64_t n = r.count(r.left(), "meta entries");
          for (uint64_t i = 0; i < n; ++i) {
            std::string k = r.str();
            meta[k] = r.str();
          }
          std::printf("  proved by: %s\n  toolchain: %s; %s; boost %s, mpfr %s, gmp %s, zstd %s, nettle %s\n", meta["generator"].c_str(), meta["compiler"].c_str(),
                      meta["flags"].c_str(), meta["boost"].c_str(), meta["mpfr"].c_str(), meta["gmp"].c_str(), meta["zstd"].c_str(), meta["nettle"].c_str());
          if (meta.count("backend")) std::printf("  prover options: backend %s, tolerance %s°\n", meta["backend"].c_str(), meta["tolerance_deg"].c_str());
          break;
        }
        case 2:
          stencil = read_stencil(s.body);
          std::printf("  stencil table: fingerprint %016llx, recomputed; equal to the mesher's table entry by entry\n", (unsigned long long)stencil->fingerprint);
          break;
        case 3: {
          if (!stencil) throw Rejection("payload structure", "an angle proof before the stencil table");
          const AngleProofReport p = check_angle_proof(s.body, *stencil, threads, fail);
          const int key = p.graded ? p.graded_rules : -1;
          if (!proofs.emplace(std::make_pair(p.row, key), p).second) throw Rejection("payload structure", "row " + std::to_string(p.row) + " proved twice");
          tot.cases += p.cases, tot.representatives += p.representatives, tot.maps += p.subproblem_maps, tot.pins += p.pins;
          tot.solved += p.solved[0] + p.solved[1] + p.solved[2];
          for (int t = 0; t < 4; ++t) tot.leaves[t] += p.leaves[t];
          std::string line = "  row " + std::to_string(p.row) + (p.graded ? " graded extension (rules " + std::to_string(p.graded_rules) + ")" : "") + ": " +
                             std::to_string(p.cases) + " cases (the placement rules give the same), " + std::to_string(p.representatives) + " representatives, " +
                             std::to_string(p.solved[0]) + "/" + std::to_string(p.solved[1]) + "/" + std::to_string(p.solved[2]) +
                             " solved dihedral/plane/exposed subproblems covering " + std::to_string(p.subproblem_maps) + " by isometries\n   ";
          for (int col = 0; col < 6; ++col) {
            const ColumnCheck& cc = p.column[col];
            line += std::string(" ") + column_name(col) + " " + (cc.status == 0 ? fixed4(cc.bound, col % 2 == 0) : "n/a") + (col < 5 ? "," : "");
          }
          std::printf("%s\n", line.c_str());
          break;
        }
        case 4: {
          if (!stencil) throw Rejection("payload structure", "a safety claim before the stencil table");
          ByteReader r(s.body, "safety section");
          const int row = r.u8();
          const bool safe = r.u8() != 0;
          r.u8();
          r.varint();
          if (row < 1 || row > kTable31Rows) r.fail("not a row of Table 3.1");
          const Table31Row& t = table31(row);
          const Safety mine = decide_safety(*stencil, RowRules{t.alpha_long, t.alpha_short, t.ordered, t.double_sided}, threads);
          if (mine.safe != safe)
            fail.add("safety", "row " + std::to_string(row) + ": the certificate claims " + (safe ? "safe" : "unsafe") + ", the exact decision is " + (mine.safe ? "safe" : "unsafe"));
          safety_claims[row] = safe;
          std::printf("  row %d safety: %s (re-decided exactly over %lld triple products)\n", row, mine.safe ? "safe" : "unsafe", (long long)mine.checked);
          break;
        }
        case 5: {
          ByteReader r(s.body, "graded combined section");
          const int row = r.u8();
          const std::string variant = r.str();
          const int rules = variant == "thesis" ? 3 : variant == "none" ? 2 : variant == "diagonal" ? 7 : -1;
          if (rules < 0) r.fail("unknown graded variant " + variant);
          const auto u = proofs.find({row, -1}), g = proofs.find({row, rules});
          if (u == proofs.end() || g == proofs.end()) throw Rejection("graded claims", "row " + std::to_string(row) + " " + variant + ": combined before both proofs");
          std::string line = "  row " + std::to_string(row) + " graded (" + variant + "):";
          for (int col = 0; col < 6; ++col) {
            const bool bounded = r.u8() == 0;
            const double b = r.f64();
            const ColumnCheck &cu = u->second.column[col], &cg = g->second.column[col];
            const bool min = col % 2 == 0;
            const bool ub = cu.status == 0, gb = cg.status == 0 || cg.status == 2;
            if (bounded) {
              const bool ok = ub && gb && (min ? b <= cu.bound : b >= cu.bound) && (cg.status == 2 || (min ? b <= cg.bound : b >= cg.bound));
              if (!ok) fail.add("bound", "row " + std::to_string(row) + " graded (" + variant + ") " + column_name(col) + ": not implied by the uniform and extension bounds");
            }
            line += std::string(" ") + column_name(col) + " " + (bounded ? fixed4(b, min) : "n/a") + (col < 5 ? "," : "");
          }
          graded_combined.push_back(line);
          std::printf("%s\n", line.c_str());
          break;
        }
        case 6: {
          const Theorem14Report t = check_theorem14_case(s.body, threads, fail);
          ++t14_cases;
          tot.t14_leaves += t.leaves, tot.t14_exact += t.exact_checks, tot.t14_split += t.split_boxes;
          std::printf("%s\n", t.summary.c_str());
          break;
        }
        default:
          throw Rejection("payload structure", "unknown section tag " + std::to_string(s.tag));
      }
    }
    // Every claimed row is proved.
    if (c.kind != CertKind::Theorem14) {
      if (!stencil) throw Rejection("payload structure", "no stencil table");
      for (int row : parse_rows(meta["rows"])) {
        if (!proofs.count({row, -1})) throw Rejection("row coverage", "row " + std::to_string(row) + " is claimed but has no proof");
        if (!safety_claims.count(row)) throw Rejection("row coverage", "row " + std::to_string(row) + " has no safety claim");
        if (c.kind == CertKind::Table32Graded)
          for (int rules : {3, 2, 7})
            if (!proofs.count({row, rules})) throw Rejection("row coverage", "row " + std::to_string(row) + " lacks a graded extension proof");
      }
    } else if (t14_cases != 4) {
      throw Rejection("case coverage", "Theorem 14 needs its four boxes, the certificate has " + std::to_string(t14_cases));
    }
  } catch (const Rejection& e) {
    std::printf("REJECTED by the %s check: %s\n", e.check.c_str(), e.what());
    return 1;
  }
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (c.kind == CertKind::Theorem14)
    std::printf("  checked: 4 boxes of p, %lld leaves (%lld exact Q(√6) checks; %lld sub-boxes of the checker's own splitting); %.1f s on %d threads\n",
                (long long)tot.t14_leaves, (long long)tot.t14_exact, (long long)tot.t14_split, secs, thread_count(threads));
  else
  std::printf("  checked: %lld cases, %lld representatives, %lld solved subproblems, %lld leaves (threshold-sign %lld, trivial-threshold %lld, bound-as-is %lld, degenerate %lld), %lld pins re-proved; %.1f s on %d threads\n",
              (long long)tot.cases, (long long)tot.representatives, (long long)tot.solved,
              (long long)(tot.leaves[0] + tot.leaves[1] + tot.leaves[2] + tot.leaves[3]), (long long)tot.leaves[0], (long long)tot.leaves[1],
              (long long)tot.leaves[2], (long long)tot.leaves[3], (long long)tot.pins, secs, thread_count(threads));
  if (!fail.empty()) {
    std::string names;
    for (const auto& n : fail.checks) names += (names.empty() ? "" : ", ") + n;
    std::printf("REJECTED by the %s check%s: %lld failures; the first:\n", names.c_str(), fail.checks.size() > 1 ? "s" : "", (long long)fail.count);
    for (const auto& s : fail.first) std::printf("  %s\n", s.c_str());
    return 1;
  }
  std::printf("ACCEPTED\n");
  return 0;
}

}  // namespace
}  // namespace certimesh::check

int main(int argc, char** argv) {
  std::string path;
  int threads = 0;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--threads" && i + 1 < argc) {
      threads = std::atoi(argv[++i]);
      if (threads < 0) {
        std::fprintf(stderr, "certimesh-check: --threads must be >= 0\n");
        return 2;
      }
    } else if (a == "-h" || a == "--help") {
      std::printf("usage: certimesh-check FILE [--threads N]\n  Re-checks a certimesh proof certificate; exit 0 accepted, 1 rejected, 2 bad usage.\n");
      return 0;
    } else if (path.empty() && a.rfind("-", 0) != 0) {
      path = a;
    } else {
      std::fprintf(stderr, "certimesh-check: unexpected argument '%s' (usage: certimesh-check FILE [--threads N])\n", a.c_str());
      return 2;
    }
  }
  if (path.empty()) {
    std::fprintf(stderr, "certimesh-check: no certificate given (usage: certimesh-check FILE [--threads N])\n");
    return 2;
  }
  try {
    return certimesh::check::run(path, threads);
  } catch (const certimesh::check::BadInput& e) {
    std::fprintf(stderr, "certimesh-check: %s\n", e.what());
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "certimesh-check: internal error: %s\n", e.what());
    return 2;
  }
}
