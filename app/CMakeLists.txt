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
  main.cpp
  prove_common.cpp)
target_link_libraries(certimesh PRIVATE certimesh_api certimesh_reports certimesh_verifier certimesh_surface_graded certimesh_meshers CLI11::CLI11)
# stuff --graded-surface reads its scheme from the source tree unless --scheme names one.
target_compile_definitions(certimesh PRIVATE CERTIMESH_DEFAULT_SURFACE_SCHEME="${PROJECT_SOURCE_DIR}/cases/schemes/surface-graded.json")
