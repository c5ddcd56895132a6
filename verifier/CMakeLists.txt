# certimesh_verifier: the proof engine — interval backends, the angle branch and bound, the
# Table 3.2 / graded provers, the witness realizer and chapter 4's lattice statements.
# Every translation unit here is compiled so that the compiler honours the dynamic rounding
# mode (-frounding-math) and never contracts a*b+c into an FMA. -frounding-math is PUBLIC so
# that everything compiled against the interval headers (tests included) gets it too.
add_library(certimesh_verifier STATIC
  alpha/alpha_box.cpp
  alpha/column_prover.cpp
  alpha/setting.cpp
  alpha/search.cpp
  alpha/witness.cpp
  angle_bnb.cpp
  angle_problem.cpp
  graded_prover.cpp
  realizer.cpp
  table32_prover.cpp
  table33.cpp
  interval/atan2_bounds.cpp
  interval/mpfr_interval.cpp
  interval/mpfr_real.cpp
  interval/oracle.cpp
  interval/self_test.cpp
  lattice/decimal.cpp
  lattice/exact_tet.cpp
  lattice/grading_constants.cpp
  lattice/lemma11.cpp
  lattice/lemma12.cpp
  lattice/proposition2.cpp
  lattice/table41.cpp
  lattice/tet_classes.cpp
  lattice/tet_enumeration.cpp
  lattice/theorem14.cpp
  lattice/theorem14_exact.cpp
  lattice/theorem14_geometry.cpp
  lattice/theorem14_min_angle30.cpp
  lattice/theorem14_objective.cpp)
target_compile_options(certimesh_verifier PUBLIC -frounding-math)
target_link_libraries(certimesh_verifier PUBLIC certimesh_cases certimesh_meshers certimesh_mesh PkgConfig::MPFR PkgConfig::GMP)
