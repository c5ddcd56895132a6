# certimesh_geometry: number-type-generic vectors, tetrahedron measures, lattices and exact
# predicates; headers only, depends on the standard library and Boost.
add_library(certimesh_geometry INTERFACE)
target_include_directories(certimesh_geometry INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}>)
target_link_libraries(certimesh_geometry INTERFACE Boost::headers)
