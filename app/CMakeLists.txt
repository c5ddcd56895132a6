file(GLOB APP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(certimesh ${APP_SOURCES})
target_link_libraries(certimesh PRIVATE certimesh_reports certimesh_verifier certimesh_meshers CLI11::CLI11)
