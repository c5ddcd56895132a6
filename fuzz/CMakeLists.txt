# libFuzzer targets, one per reader. Configure on its own (clang++ only):
#   cmake -S . -B build-fuzz -DCERTIMESH_FUZZ=ON -DCMAKE_CXX_COMPILER=clang++
# Only the reader sources, mesh/'s topology and the geometry headers are compiled, with
# ASan + UBSan.
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(FATAL_ERROR "CERTIMESH_FUZZ needs clang++ (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
endif()
# -O1 (after the build type's -O3): quicker to build, the usual level for sanitizer runs.
set(CERTIMESH_SANITIZE -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g -O1)

set(IO ${PROJECT_SOURCE_DIR}/meshers/io)
add_library(certimesh_fuzz_readers STATIC
  ${IO}/text_scanner.cpp ${IO}/scalar_type.cpp ${IO}/output_file.cpp ${PROJECT_SOURCE_DIR}/mesh/mesh_topology.cpp
  ${IO}/obj_format.cpp ${IO}/stl_format.cpp ${IO}/off_format.cpp ${IO}/ply_format.cpp
  ${IO}/zlib_codec.cpp ${IO}/volume_image.cpp ${IO}/nrrd_format.cpp ${IO}/metaimage_format.cpp
  ${IO}/vtu_format.cpp ${IO}/gmsh_format.cpp ${IO}/medit_format.cpp ${IO}/tetgen_format.cpp
  ${IO}/mesh_io.cpp ${PROJECT_SOURCE_DIR}/mesh/mesh_quality.cpp
  ${PROJECT_SOURCE_DIR}/meshers/domains/image_domain.cpp)
target_compile_options(certimesh_fuzz_readers PRIVATE -fsanitize=fuzzer-no-link ${CERTIMESH_SANITIZE})
target_link_libraries(certimesh_fuzz_readers PUBLIC fmt::fmt ZLIB::ZLIB Boost::headers nlohmann_json::nlohmann_json)

foreach(format obj stl off ply nrrd metaimage vtu gmsh medit tetgen)
  add_executable(fuzz-${format} fuzz_${format}.cpp)
  target_compile_options(fuzz-${format} PRIVATE -fsanitize=fuzzer ${CERTIMESH_SANITIZE})
  target_link_options(fuzz-${format} PRIVATE -fsanitize=fuzzer ${CERTIMESH_SANITIZE})
  target_link_libraries(fuzz-${format} PRIVATE certimesh_fuzz_readers)
endforeach()
