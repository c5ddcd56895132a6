#include "verifier/lattice/grading_constants.hpp"

#include "verifier/interval/mpfr_interval.hpp"

namespace certimesh::verifier::lattice {

namespace {
using verifier::MpfrInterval;
Decimal dec(const MpfrInterval& x, int places, DecimalRounding m) { return enclosure_decimal(x.lower_mpfr(), x.upper_mpfr(), places, m); }
GradingConstant finish(const char* sec, const MpfrInterval& a, const MpfrInterval& b, const MpfrInterval& C) {
  return {sec, dec(a, 4, DecimalRounding::Nearest), dec(b, 4, DecimalRounding::Nearest), dec(C, 3, DecimalRounding::Up), dec(C, 6, DecimalRounding::Nearest)};
}
}  // namespace

GradingConstant grading_constant_4_4() {
  MpfrInterval::PrecisionScope prec(128);
  const MpfrInterval s3 = sqrt(MpfrInterval(3)), s5 = sqrt(MpfrInterval(5));
  const MpfrInterval a = MpfrInterval(2) * s3 + s5, b = s3 + s5;
  const MpfrInterval C = max(MpfrInterval(1) + a, MpfrInterval(1) + MpfrInterval(2) * b / s3);
  return finish("4.4.2 (Theorem 13)", a, b, C);
}

GradingConstant grading_constant_4_5() {
  MpfrInterval::PrecisionScope prec(128);
  const MpfrInterval s3 = sqrt(MpfrInterval(3)), s5 = sqrt(MpfrInterval(5)), s6 = sqrt(MpfrInterval(6));
  const MpfrInterval sigma = (MpfrInterval(2) + s6) / MpfrInterval(4), rho = s3 * sigma;
  const MpfrInterval alpha = (MpfrInterval(1) + MpfrInterval(4) * rho / s3) * (s3 + MpfrInterval(2) * rho) + s5 / MpfrInterval(2);
  const MpfrInterval a = alpha + s5 + MpfrInterval(5) * s3 + MpfrInterval(5) * rho;
  const MpfrInterval b = (a + s5) / MpfrInterval(2);
  const MpfrInterval C = max(MpfrInterval(1) + a, MpfrInterval(1) + MpfrInterval(2) * b / sigma);
  return finish("4.5.2", a, b, C);
}

}  // namespace certimesh::verifier::lattice
