# Number-type-generic geometry: headers only, depends on the standard library and Boost.
add_library(certimesh_geometry INTERFACE)
target_include_directories(certimesh_geometry INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(certimesh_geometry INTERFACE Boost::headers)
