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
# One object for all the commands (a unity build): each source includes CLI11 2.1 (header only)
# and nlohmann/json, whose inline code every object compiled again — cmd_prove.cpp, 22 lines,
# cost 29.7 CPU s sanitized. The 12 sources in one object: 127 CPU s sanitized, against
# ≈ 590 for the 12 objects (README.md, "Tests"). Names in a source's unnamed namespace must
# therefore differ across the commands.
set_target_properties(certimesh PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 0)
# stuff --graded-surface's default scheme when not installed (default_scheme.hpp): the source
# tree's path, on that one file only, so the program's other objects do not depend on it.
# Its own object, outside the unity build, for the same reason.
set_source_files_properties(default_scheme.cpp PROPERTIES COMPILE_DEFINITIONS CERTIMESH_SOURCE_SCHEMES_DIR="${PROJECT_SOURCE_DIR}/cases/schemes"
                            SKIP_UNITY_BUILD_INCLUSION ON)
