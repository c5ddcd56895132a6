file(GLOB MESHER_SOURCES CONFIGURE_DEPENDS
  ${CMAKE_CURRENT_SOURCE_DIR}/domains/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/stuffing/*.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/io/*.cpp)
add_library(certimesh_meshers STATIC ${MESHER_SOURCES})
target_link_libraries(certimesh_meshers PUBLIC certimesh_geometry fmt::fmt nlohmann_json::nlohmann_json Threads::Threads)
add_subdirectory(refinement)
