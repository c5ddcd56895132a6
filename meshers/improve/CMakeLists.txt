# certimesh_improve: mesh improvement that never leaves the proven bounds (smoothing, flips,
# edge removal, ...) on its own mutable tet complex. Uses mesh/ and the cut functions of
# domains/ (to keep boundary vertices on the zero-surface); never cases/ or verifier/.
add_library(certimesh_improve STATIC
  contraction.cpp
  edge_removal.cpp
  face_removal.cpp
  flip_with_move.cpp
  improver.cpp
  insertion.cpp
  operation.cpp
  smoothing.cpp
  surface_projection.cpp
  tet_complex.cpp
  tet_quality.cpp
  vertex_coloring.cpp)
target_link_libraries(certimesh_improve PUBLIC certimesh_mesh certimesh_geometry nlohmann_json::nlohmann_json Threads::Threads)
# Everything that links the meshers (app, tests, bench) gets the improver too.
target_link_libraries(certimesh_meshers PUBLIC certimesh_improve)
