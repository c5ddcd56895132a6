# The Python module `certimesh` (pybind11 over the public API, include/certimesh/): the
# extension _certimesh and the pure-Python package around it (certimesh/). Built into
# ${PROJECT_BINARY_DIR}/python/certimesh, where the pytest suite (python/tests) imports it;
# `pip install .` builds the same target through setup.py.
#
# The interpreter: Debian's /usr/bin/python3 unless Python3_EXECUTABLE says otherwise. It is
# the one that sees Debian's numpy, meshio, pytest, gmsh and paraview modules (a pyenv or
# other python3 first on PATH would not); setup.py passes the interpreter pip runs.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3)
endif()
# Without pybind11 or the Python headers (`make demo` does not install them) the module is
# skipped, unless the test suite, which tests it, is built.
find_package(Python3 3.8 COMPONENTS Interpreter Development.Module)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG)
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  if(CERTIMESH_TESTS)
    message(FATAL_ERROR "the Python module needs python3-dev and pybind11-dev (scripts/install-deps.sh installs them)")
  endif()
  message(STATUS "certimesh: Python module skipped (no Python headers or pybind11)")
  return()
endif()

pybind11_add_module(_certimesh src/module.cpp)
target_link_libraries(_certimesh PRIVATE certimesh_api)
set(CERTIMESH_PY_DIR ${PROJECT_BINARY_DIR}/python/certimesh)
set_target_properties(_certimesh PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CERTIMESH_PY_DIR})
# The pure-Python part beside the extension, refreshed on every build.
set(CERTIMESH_PY_FILES certimesh/__init__.py certimesh/_certimesh.pyi certimesh/py.typed)
foreach(f ${CERTIMESH_PY_FILES})
  add_custom_command(TARGET _certimesh POST_BUILD
                     COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/${f} ${PROJECT_BINARY_DIR}/python/${f})
endforeach()

if(CERTIMESH_TESTS)
  # pytest over the module and the real clients (meshio, gmsh, ParaView): each client test
  # skips with a reason when its program is missing; scripts/install-deps.sh installs them.
  add_test(NAME python.pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests
           WORKING_DIRECTORY ${PROJECT_BINARY_DIR})
  set_tests_properties(python.pytest PROPERTIES
                       ENVIRONMENT "PYTHONPATH=${PROJECT_BINARY_DIR}/python;CERTIMESH_SOURCE_DIR=${PROJECT_SOURCE_DIR};CERTIMESH_CLI=$<TARGET_FILE:certimesh>"
                       LABELS "slow;cli")
endif()
