# certimesh-refine-vs-peers (lattice refinement against the meshers it competes with): rounds of one domain (unit sphere), one target size:
# certimesh refine vs CGAL Mesh_3 (perturb + exude) vs TetGen -q (the Debian `tetgen`
# binary, called through std::system; skipped with a message when absent). Writes the
# Markdown report reports/refinement-vs-peers.md (or argv[1]).
# A separate executable: bench/'s sources form one benchmark_main binary.
# CGAL 5.5 is header-only and used directly, as in meshers/refinement/ (no
# find_package(CGAL): its FindMPFR clashes with the top level's pkg_check_modules); it needs
# GMP and MPFR at link time and -frounding-math for its interval filters under GCC.
# Not part of `all` (CGAL Mesh_3 compiles slowly and no test needs it): `make bench` builds it.
add_executable(certimesh-refine-vs-peers EXCLUDE_FROM_ALL refine_vs_peers.cpp)
target_link_libraries(certimesh-refine-vs-peers PRIVATE certimesh_meshers PkgConfig::GMP PkgConfig::MPFR)
target_compile_options(certimesh-refine-vs-peers PRIVATE -frounding-math)
