find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(certimesh-tests ${TEST_SOURCES})
target_link_libraries(certimesh-tests PRIVATE certimesh_reports certimesh_verifier certimesh_meshers GTest::gtest GTest::gtest_main)
target_compile_definitions(certimesh-tests PRIVATE
  CERTIMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CERTIMESH_CLI="$<TARGET_FILE:certimesh>")
add_dependencies(certimesh-tests certimesh)
gtest_discover_tests(certimesh-tests TEST_LIST certimesh_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 900)
# Labels fast / slow / proof / cli by test name (ctest -L fast: the edit-test loop).
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/labels.cmake)
