# certimesh_api: the public C++ API (include/certimesh/), a thin facade over the library, and
# the `stuff` run and improvement step the CLI shares with it (stuff_run.*, improve_run.*).
# Exported and installed as certimesh::certimesh (cmake/certimeshConfig.cmake.in): a consumer links this target only;
# the internal static libraries come along as link-only dependencies, so none of their
# compile flags (e.g. the verifier's -frounding-math) or headers leak into the consumer.
add_library(certimesh_api STATIC
  certimesh.cpp
  improve_run.cpp
  stuff_run.cpp)
target_include_directories(certimesh_api PUBLIC
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_definitions(certimesh_api PRIVATE CERTIMESH_VERSION="${PROJECT_VERSION}")
target_compile_features(certimesh_api PUBLIC cxx_std_20)
target_link_libraries(certimesh_api PRIVATE certimesh_reports certimesh_verifier certimesh_cases certimesh_meshers certimesh_mesh)
set_target_properties(certimesh_api PROPERTIES EXPORT_NAME certimesh OUTPUT_NAME certimesh)
add_library(certimesh::certimesh ALIAS certimesh_api)
