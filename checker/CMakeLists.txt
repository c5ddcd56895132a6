# certimesh-check: the independent certificate checker. Its own small code and Arb balls; it
# imports nothing from cases/, verifier/, reports/ or app/. It shares with the prover only
# the stencil table's source (meshers/stuffing/stencil_table.cpp, compiled here, with the
# header-only geometry it includes), so that it checks the table the mesher really uses.
# certimesh_check holds everything but main(), so that the mutation tool of the tests
# (tests/certificate_mutate.cpp) locates fields with the checker's own parser.
find_library(ARB_LIBRARY NAMES flint-arb arb REQUIRED)   # Debian libflint-arb-dev
find_library(FLINT_LIBRARY NAMES flint REQUIRED)
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx)
add_library(certimesh_check STATIC
  angle_leaf.cpp
  angle_proof.cpp
  ball.cpp
  enumerate.cpp
  exact.cpp
  graded.cpp
  q6.cpp
  reader.cpp
  rules.cpp
  stencil.cpp
  theorem14.cpp
  tiling.cpp
  ${PROJECT_SOURCE_DIR}/meshers/stuffing/stencil_table.cpp)
target_link_libraries(certimesh_check PUBLIC ${ARB_LIBRARY} ${FLINT_LIBRARY} PkgConfig::GMPXX PkgConfig::GMP PkgConfig::ZSTD PkgConfig::NETTLE ZLIB::ZLIB Threads::Threads)
add_executable(certimesh-check main.cpp)
target_link_libraries(certimesh-check PRIVATE certimesh_check)
