file(GLOB MESHER_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/domains/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/stuffing/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
add_library(certimesh_meshers STATIC ${MESHER_SOURCES})
# zlib: gzip/zlib-compressed image data (NRRD, MetaImage).
find_package(ZLIB REQUIRED)
target_link_libraries(certimesh_meshers PUBLIC certimesh_geometry fmt::fmt nlohmann_json::nlohmann_json Threads::Threads ZLIB::ZLIB)
add_subdirectory(refinement)
