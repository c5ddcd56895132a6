# certimesh-check: the independent certificate checker. Its own small code and Arb balls; it
# imports nothing from cases/, verifier/, reports/ or app/. It shares with the prover only
# the stencil table's source (meshers/stuffing/stencil_table.cpp, compiled here, with the
# header-only geometry it includes), so that it checks the table the mesher really uses.
find_library(ARB_LIBRARY NAMES flint-arb arb REQUIRED)   # Debian libflint-arb-dev
find_library(FLINT_LIBRARY NAMES flint REQUIRED)
pkg_check_modules(GMPXX REQUIRED IMPORTED_TARGET gmpxx)
add_executable(certimesh-check
  angle_leaf.cpp
  angle_proof.cpp
  ball.cpp
  enumerate.cpp
  exact.cpp
  graded.cpp
  main.cpp
  reader.cpp
  rules.cpp
  stencil.cpp
  theorem14.cpp
  tiling.cpp
  ${PROJECT_SOURCE_DIR}/meshers/stuffing/stencil_table.cpp)
target_link_libraries(certimesh-check PRIVATE ${ARB_LIBRARY} ${FLINT_LIBRARY} PkgConfig::GMPXX PkgConfig::GMP PkgConfig::ZSTD PkgConfig::NETTLE ZLIB::ZLIB Threads::Threads)
