// The certificate layout's constants on the writer's side (the layout is specified in
// checker/FORMAT.md; the checker has its own copy of these numbers, on purpose).
#pragma once
#include <cstdint>

namespace certimesh::verifier::certificate {

inline constexpr char kMagic[8] = {'C', 'M', 'S', 'H', 'C', 'E', 'R', 'T'};
inline constexpr uint16_t kFormatVersion = 1;
inline constexpr int kHeaderBytes = 64;

enum class Codec : uint8_t { Zstd = 1, Zlib = 2 };
enum class Kind : uint8_t { Table32 = 1, Table32Graded = 2, Theorem14 = 3 };

// Section tags.
enum class Tag : uint8_t {
  Meta = 1,            // key/value strings: generator, toolchain, flags, libraries, options
  Stencil = 2,         // the stencil table and its fingerprint
  AngleProof = 3,      // one enumeration (a Table 3.1 row, or a graded extension) and its columns
  Safety = 4,          // the row's safety claim (Table 3.1's "safe?")
  GradedCombined = 5,  // a graded row's bounds: the worse of the uniform and extension proofs
  Theorem14Case = 6,   // one box of Theorem 14: its star, searches and exact checks
};

// Placement codes of a case vertex.
inline constexpr uint8_t kPlacementFixed = 0;  // a lattice point labelled + (or −)
inline constexpr uint8_t kPlacementCut = 1;    // the cut point on the stencil reference's edge
// 2 + 3·line + part: a vertex labelled 0 on asterisk line `line` (0..6, the owned direction
// table), part 0 the whole line, 1 the half toward P + D, 2 the half toward P − D.
inline constexpr uint8_t kPlacementZero0 = 2;

// Leaf closure codes.
enum class LeafTest : uint8_t {
  ThresholdSign = 0,
  TrivialThreshold = 1,
  BoundAsIs = 2,
  Degenerate = 3,
  EnclosureBound = 4,
  QueuedBound = 5,
  Conjunction = 6,
  Undecided = 7,
  ExactCorner = 8,
  ExactSegment = 9,
  Counterexample = 10,
};

}  // namespace certimesh::verifier::certificate
