# certimesh_verifier: the proof engine — interval backends, the angle branch and bound, the
# Table 3.2 / graded provers, the witness realizer and chapter 4's lattice statements.
# Every translation unit here is compiled so that the compiler honours the dynamic rounding
# mode (-frounding-math) and never contracts a*b+c into an FMA. -frounding-math is PUBLIC so
# that everything compiled against the interval headers (tests included) gets it too.
add_library(certimesh_verifier STATIC
  alpha/alpha_box.cpp
  alpha/column_prover.cpp
  alpha/pareto.cpp
  alpha/setting.cpp
  alpha/search.cpp
  alpha/unsafe_box.cpp
  alpha/witness.cpp
  angle_bnb.cpp
  angle_problem.cpp
  certificate/angle_certificate.cpp
  certificate/certificate_file.cpp
  certificate/container.cpp
  certificate/table32_certificate.cpp
  certificate/theorem14_certificate.cpp
  graded_prover.cpp
  realizer.cpp
  scheme_prover.cpp
  scheme_witness.cpp
  stencil_search.cpp
  table32_prover.cpp
  table33.cpp
  interval/atan2_bounds.cpp
  interval/mpfr_interval.cpp
  interval/mpfr_real.cpp
  interval/mpfr_thread_caches.cpp
  interval/oracle.cpp
  interval/self_test.cpp
  interval/shadow.cpp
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
  lattice/theorem14_objective.cpp
  lattice/theorem14_symmetry.cpp)
target_compile_options(certimesh_verifier PUBLIC -frounding-math)
# Shadow mode (verifier/interval/shadow.hpp): every rounded endpoint of Interval and
# IntervalFast is checked against MPFR. A debug build; CI runs it on one row (make shadow-test).
option(CERTIMESH_SHADOW "Check every interval endpoint against MPFR (slow; debug)" OFF)
if(CERTIMESH_SHADOW)
  target_compile_definitions(certimesh_verifier PUBLIC CERTIMESH_SHADOW=1)
endif()
target_link_libraries(certimesh_verifier PUBLIC certimesh_parallel certimesh_cases certimesh_meshers certimesh_mesh PkgConfig::MPFR PkgConfig::GMP)
# scheme_witness.cpp replays a scheme's witnesses through the surface-graded mesher.
target_link_libraries(certimesh_verifier PUBLIC certimesh_surface_graded)
# The certificate writer (certificate/): zstd or zlib compression, SHA-256 from nettle; it
# records the flags the proof was compiled with.
target_link_libraries(certimesh_verifier PRIVATE PkgConfig::ZSTD PkgConfig::NETTLE ZLIB::ZLIB)
set_source_files_properties(certificate/certificate_file.cpp PROPERTIES COMPILE_DEFINITIONS
  "CERTIMESH_BUILD_FLAGS=\"${CMAKE_BUILD_TYPE}: ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${CMAKE_BUILD_TYPE_UPPER}} -frounding-math -ffp-contract=off -fno-fast-math\"")
