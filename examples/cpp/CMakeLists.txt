# A consumer of the installed certimesh package:
#   cmake -S examples/cpp -B build-example -DCMAKE_PREFIX_PATH=<install prefix>
#   cmake --build build-example && build-example/certimesh-example
cmake_minimum_required(VERSION 3.20)
project(certimesh_example LANGUAGES CXX)
find_package(certimesh CONFIG REQUIRED)
add_executable(certimesh-example main.cpp)
target_link_libraries(certimesh-example PRIVATE certimesh::certimesh)
