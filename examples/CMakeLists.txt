# examples/cpp against the installed package, as a CTest test: install this build into a
# temporary prefix, configure and build the consumer project there, run it.
add_test(NAME examples.cpp_consumer
         COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR} -DSOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/cpp
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/consumer -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/consumer_test.cmake)
set_tests_properties(examples.cpp_consumer PROPERTIES LABELS "slow" TIMEOUT 900)
