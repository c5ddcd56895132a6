# certimesh_meshers: the cut functions (domains/), isosurface stuffing (stuffing/) and the
# mesh and image readers and writers (io/); the lattice refinement mesher is its own target
# (refinement/), linked in below. Depends on mesh/ and geometry/.
add_library(certimesh_meshers STATIC
  domains/evaluation_threads.cpp
  domains/fast_winding_number.cpp
  domains/image_domain.cpp
  domains/lattice_config.cpp
  domains/shapes.cpp
  domains/triangle_bvh.cpp
  domains/triangle_surface.cpp
  stuffing/alpha_table.cpp
  stuffing/cut_points.cpp
  stuffing/domain_search.cpp
  stuffing/graded_background.cpp
  stuffing/graded_lattice.cpp
  stuffing/graded_octree.cpp
  stuffing/graded_point_index.cpp
  stuffing/graded_stuffer.cpp
  stuffing/grid_family.cpp
  stuffing/lattice_grid.cpp
  stuffing/quadruple_zero.cpp
  stuffing/stencil_table.cpp
  stuffing/stuffing_options.cpp
  stuffing/surface_graded_edges.cpp
  stuffing/size_field.cpp
  stuffing/uniform_stuffer.cpp
  stuffing/warping.cpp
  stuffing/warping_rule.cpp
  io/gmsh_format.cpp
  io/histogram_svg.cpp
  io/medit_format.cpp
  io/mesh_io.cpp
  io/metaimage_format.cpp
  io/nrrd_format.cpp
  io/obj_format.cpp
  io/off_format.cpp
  io/output_file.cpp
  io/ply_format.cpp
  io/points_file.cpp
  io/scalar_type.cpp
  io/stl_format.cpp
  io/tetgen_format.cpp
  io/text_scanner.cpp
  io/volume_image.cpp
  io/vtu_format.cpp
  io/zlib_codec.cpp)
# zlib: gzip/zlib-compressed image data (NRRD, MetaImage).
find_package(ZLIB REQUIRED)
target_link_libraries(certimesh_meshers PUBLIC certimesh_mesh certimesh_geometry fmt::fmt nlohmann_json::nlohmann_json Threads::Threads ZLIB::ZLIB)
add_subdirectory(refinement)
add_subdirectory(improve)
# The surface-graded mesher (issue 17) reads its background classes from a scheme
# (cases/scheme.hpp) and the red-green closure and Kuhn bisection the prover's patches use
# (cases/surface_patches.hpp).
add_library(certimesh_surface_graded STATIC
  stuffing/kuhn_grid.cpp
  stuffing/surface_graded_classes.cpp
  stuffing/surface_graded_extremes.cpp
  stuffing/surface_graded_grid.cpp
  stuffing/surface_graded_pinches.cpp
  stuffing/surface_graded_sizes.cpp
  stuffing/surface_graded_stuffer.cpp)
target_link_libraries(certimesh_surface_graded PUBLIC certimesh_cases certimesh_meshers)
