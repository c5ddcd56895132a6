# certimesh: the command-line program (stuff, refine, quality, prove ...).
add_executable(certimesh
  cmd_improve.cpp
  cmd_prove.cpp
  cmd_prove_graded.cpp
  cmd_prove_lattice.cpp
  cmd_prove_scheme.cpp
  cmd_prove_stuffing.cpp
  cmd_quality.cpp
  cmd_refine.cpp
  cmd_search_alpha.cpp
  cmd_stuff.cpp
  default_scheme.cpp
  main.cpp
  prove_common.cpp)
target_link_libraries(certimesh PRIVATE certimesh_api certimesh_reports certimesh_verifier certimesh_surface_graded certimesh_meshers CLI11::CLI11)
# stuff --graded-surface's default scheme when not installed (default_scheme.hpp): the source
# tree's path, on that one file only, so the program's other objects do not depend on it.
set_source_files_properties(default_scheme.cpp PROPERTIES COMPILE_DEFINITIONS CERTIMESH_SOURCE_SCHEMES_DIR="${PROJECT_SOURCE_DIR}/cases/schemes")
