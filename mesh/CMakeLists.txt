# certimesh_mesh: TetMesh, its face/edge topology and its quality statistics — the mesh every
# mesher emits and every writer, quality check and witness realizer reads. Depends on
# geometry/ only (plus fmt, nlohmann_json and threads from the system).
add_library(certimesh_mesh STATIC
  mesh_quality.cpp
  mesh_topology.cpp)
target_link_libraries(certimesh_mesh
  PUBLIC certimesh_geometry nlohmann_json::nlohmann_json
  PRIVATE fmt::fmt Threads::Threads)
