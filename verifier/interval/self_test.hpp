// Start-up self-test of the interval layer: run once when the CLI starts, before any
// proof. Returns false (and a description in *failure, if given) when this build/CPU does
// not deliver outward rounding, e.g. the compiler folded or moved the arithmetic, the FPU
// flushes subnormals to zero, or the rounding mode is not restored.
//
// Checks (fixed seed, ~2000 random operand pairs, a few milliseconds):
//  * Interval and IntervalFast (+ - * / sqrt) on point operands: endpoints EQUAL MPFR's
//    RNDD/RNDU results of the same doubles (1600 narrow-range pairs, 400 full-range pairs
//    including subnormals and overflow);
//  * on interval operands: endpoints equal the extreme MPFR-rounded corner results;
//  * MpfrInterval at 53 bits gives the same endpoints as Interval on point operands;
//  * 1/3 and sqrt(2) have nonzero width, 1/4 and sqrt(4) zero width (directed rounding
//    is really in effect, constants are not folded);
//  * the FPU does not flush subnormals (FTZ/DAZ); the caller's rounding mode (x87 and
//    SSE) is round-to-nearest on entry and unchanged after
//    Interval operations; RoundingScope restores it;
//  * atan2_bounds gives exactly [45, 45], [90, 90], [135, 135] for (1, 1), (1, 0), (1, -1)
//    and a nonzero-width range around atan2(1, 3).
#pragma once

#include <string>

namespace certimesh::verifier {

bool interval_self_test(std::string* failure = nullptr);

}  // namespace certimesh::verifier
