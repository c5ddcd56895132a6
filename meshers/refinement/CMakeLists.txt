# certimesh_refinement: the lattice refinement mesher (thesis ch. 4) on CGAL's
# Delaunay_triangulation_3. CGAL 5.5 is header-only; it is used in this directory only
# (the public header is CGAL-free). We do not call
# find_package(CGAL): its FindMPFR clashes with the top level's pkg_check_modules(MPFR ...)
# variables. CGAL needs GMP and MPFR at link time and -frounding-math for its interval
# filters under GCC (what CGAL::CGAL would add); both are PRIVATE so nothing leaks into the
# rest of the project's flags.
add_library(certimesh_refinement STATIC
  dyadic_grid.cpp
  exact_radicals.cpp
  lattice_choice.cpp
  lattice_refinement.cpp
  quality_test.cpp)
target_link_libraries(certimesh_refinement PUBLIC certimesh_mesh certimesh_geometry PRIVATE PkgConfig::MPFR PkgConfig::GMP)
target_compile_options(certimesh_refinement PRIVATE -frounding-math)
# Everything that links the meshers (app, tests, bench) gets the refinement mesher too.
target_link_libraries(certimesh_meshers PUBLIC certimesh_refinement)
