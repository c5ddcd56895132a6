cmake_minimum_required(VERSION 3.20)
project(certimesh VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# No contraction anywhere: an FMA changes a rounding the proofs reason about, and the
# mesher's measured angles must be the ones the `double` formulas define. Never fast-math.
add_compile_options(-Wall -Wextra -ffp-contract=off -fno-fast-math)
# GCC 12's -Wrestrict misfires inside libstdc++'s std::string operator+ (GCC bug 105329).
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_CXX_COMPILER_VERSION VERSION_GREATER_EQUAL 12)
  add_compile_options(-Wno-restrict)
endif()
# CI (the Makefile's default flags) builds warning-free: every warning in every target of the
# tree, the fuzz build's included, is an error. Set here, before any target exists.
option(CERTIMESH_WERROR "Treat compiler warnings as errors" OFF)
if(CERTIMESH_WERROR)
  add_compile_options(-Werror)
endif()

# The Python module is a shared object that links the static libraries: they are built as
# position-independent code. -fno-semantic-interposition keeps GCC inlining across the
# library's own global functions as it does without -fPIC.
option(CERTIMESH_PIC "Build position-independent code (needed by the Python module)" ON)
if(CERTIMESH_PIC)
  set(CMAKE_POSITION_INDEPENDENT_CODE ON)
  add_compile_options(-fno-semantic-interposition)
endif()

# The sanitizer build (`make asan-test`; its core, `make asan-core-test`, is in `make test`):
# the whole tree and test suite with AddressSanitizer and UndefinedBehaviorSanitizer, every
# finding fatal: GCC's ASan never recovers (there is no -fsanitize-recover=address here) and
# -fno-sanitize-recover=undefined makes every check of the undefined group end the process too
# (UBSan would otherwise print and go on, and a test would pass on undefined behaviour) -- for
# these two sanitizers the same as =all. The runtime options (exit code 99, leak check,
# suppressions) are CTest properties (tests/CMakeLists.txt), so a plain `ctest` in the build
# directory uses them. CERTIMESH_SANITIZE_OPT (default -O1; it comes after CMAKE_BUILD_TYPE's
# -O3, so it wins) is the optimisation level of that build.
option(CERTIMESH_SANITIZE "Build with -fsanitize=address,undefined (every finding fatal)" OFF)
set(CERTIMESH_SANITIZE_OPT "-O1" CACHE STRING "Optimisation flag of the CERTIMESH_SANITIZE build")
if(CERTIMESH_SANITIZE)
  add_compile_options(${CERTIMESH_SANITIZE_OPT} -g1 -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# The libFuzzer targets of the readers build alone, in their own build directory (fuzz/).
option(CERTIMESH_FUZZ "Build only the libFuzzer targets (needs clang++)" OFF)
if(CERTIMESH_FUZZ)
  find_package(Boost 1.74 REQUIRED)
  find_package(fmt REQUIRED)
  find_package(ZLIB REQUIRED)
  find_package(nlohmann_json 3 REQUIRED)  # mesh_quality (the tetrahedral-mesh targets)
  include_directories(${PROJECT_SOURCE_DIR})
  add_subdirectory(fuzz)
  return()
endif()

find_package(Boost 1.74 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(fmt REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(MPFR REQUIRED IMPORTED_TARGET mpfr)
pkg_check_modules(GMP REQUIRED IMPORTED_TARGET gmp)
# MPI (Open MPI: libopenmpi-dev, openmpi-bin) is optional: with it, `mpirun -np K certimesh
# prove ...` shares a proof over K ranks; without it (or with -DCERTIMESH_MPI=OFF) every
# run is one process and its threads.
option(CERTIMESH_MPI "Share the proofs over MPI ranks when MPI is installed" ON)
set(CERTIMESH_HAVE_MPI OFF)
if(CERTIMESH_MPI)
  find_package(MPI COMPONENTS CXX)
  if(MPI_CXX_FOUND)
    set(CERTIMESH_HAVE_MPI ON)
  else()
    message(STATUS "MPI not found: certimesh runs as one process (install libopenmpi-dev for mpirun)")
  endif()
endif()
# Proof certificates: zstd compression, SHA-256 (nettle); the checker's ball arithmetic (Arb).
pkg_check_modules(ZSTD REQUIRED IMPORTED_TARGET libzstd)
pkg_check_modules(NETTLE REQUIRED IMPORTED_TARGET nettle)
find_package(ZLIB REQUIRED)
string(TOUPPER "${CMAKE_BUILD_TYPE}" CMAKE_BUILD_TYPE_UPPER)

include_directories(${PROJECT_SOURCE_DIR})
# Before the subdirectories: api/ exports $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>, which
# a fresh configure would otherwise leave empty (the cache only has it from the second run on).
include(GNUInstallDirs)

add_subdirectory(geometry)
add_subdirectory(parallel)
add_subdirectory(mesh)
add_subdirectory(meshers)
add_subdirectory(cases)
add_subdirectory(verifier)
add_subdirectory(reports)
add_subdirectory(api)
add_subdirectory(app)
add_subdirectory(checker)

# The installable package: the public headers, libcertimesh.a (certimesh::certimesh) with the
# internal static libraries it needs at link time, the certimesh binary, and a CMake config
# that finds the system packages they link (cmake/certimeshConfig.cmake.in).
include(CMakePackageConfigHelpers)
set(CERTIMESH_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/certimesh)
install(TARGETS certimesh_api certimesh_reports certimesh_verifier certimesh_cases certimesh_meshers certimesh_refinement
                certimesh_improve certimesh_surface_graded certimesh_mesh certimesh_parallel certimesh_geometry
        EXPORT certimeshTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(TARGETS certimesh RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/certimesh DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# The committed schemes: `stuff --graded-surface` reads surface-graded.json (the best scheme found)
# and red-green-local-size-cut.json (--grid red-green) from here when installed.
install(DIRECTORY cases/schemes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/certimesh/schemes FILES_MATCHING PATTERN "*.json")
install(EXPORT certimeshTargets NAMESPACE certimesh:: DESTINATION ${CERTIMESH_CMAKE_DIR})
configure_package_config_file(cmake/certimeshConfig.cmake.in ${PROJECT_BINARY_DIR}/certimeshConfig.cmake
                              INSTALL_DESTINATION ${CERTIMESH_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/certimeshConfigVersion.cmake COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/certimeshConfig.cmake ${PROJECT_BINARY_DIR}/certimeshConfigVersion.cmake
        DESTINATION ${CERTIMESH_CMAKE_DIR})

# The test suite and the benchmarks (GoogleTest, Google Benchmark). `make demo` builds without
# them: the certimesh binary needs neither, nor their packages.
option(CERTIMESH_TESTS "Build the test suite and the benchmarks" ON)
if(CERTIMESH_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(bench)
  # The sanitizer build (`make asan-test`) builds only certimesh and certimesh-tests: the
  # installed package and an instrumented module in an uninstrumented python3 are not its.
  if(NOT CERTIMESH_SANITIZE)
    add_subdirectory(examples)
  endif()
endif()

# The Python module (python/): needs pybind11 and the Python headers; `pip install .` builds
# it through this same CMake project (setup.py). After the tests: its pytest suite is a test.
option(CERTIMESH_PYTHON "Build the Python module (pybind11)" ON)
if(CERTIMESH_PYTHON AND NOT CERTIMESH_SANITIZE)
  add_subdirectory(python)
endif()
