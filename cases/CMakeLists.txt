# certimesh_cases: the case enumerator — every background tetrahedron class, stencil
# tetrahedron and vertex placement of a scheme, read from the mesher's own tables.
add_library(certimesh_cases STATIC
  class_stencils.cpp
  enumerator.cpp
  graded_cases.cpp
  placement.cpp
  scheme.cpp
  scheme_cases.cpp
  surface_patches.cpp)
target_link_libraries(certimesh_cases PUBLIC certimesh_meshers)
