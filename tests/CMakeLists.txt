find_package(GTest REQUIRED)
include(GoogleTest)
# certimesh-tests: every GoogleTest suite (one test_*.cpp per source unit) and the tests'
# support code (support_*), in one binary; CTest sees each test through gtest_discover_tests.
add_executable(certimesh-tests
  test_api_certimesh.cpp
  support_cube_grid_mesh.cpp
  test_alpha_box.cpp
  test_alpha_column_prover.cpp
  test_alpha_pareto.cpp
  test_alpha_pareto_plot.cpp
  test_alpha_search.cpp
  test_alpha_setting.cpp
  test_alpha_unsafe_box.cpp
  test_alpha_witness.cpp
  test_angle_bnb.cpp
  test_bnb_branch_and_bound.cpp
  test_case_enumerator.cpp
  test_certificate_check.cpp
  test_class_stencils.cpp
  test_cli_graded_inputs.cpp
  test_cli_image.cpp
  test_cli_prove.cpp
  test_cli_improve.cpp
  test_cli_prove_scheme.cpp
  test_cli_real_models.cpp
  test_cli_search_alpha.cpp
  test_cli_stuff.cpp
  test_exact_orientation.cpp
  test_fnv1a.cpp
  test_graded_background.cpp
  test_graded_lattice.cpp
  test_sorted_key_cursors.cpp
  test_graded_octree.cpp
  test_graded_point_index.cpp
  test_graded_proof.cpp
  test_graded_reference_meshes.cpp
  test_graded_stuffer.cpp
  test_image_domain.cpp
  test_image_io.cpp
  test_improve_contraction.cpp
  test_improve_edge_removal.cpp
  test_improve_face_removal.cpp
  test_improve_flip_with_move.cpp
  test_improve_improver.cpp
  test_improve_insertion.cpp
  test_improve_smoothing.cpp
  test_improve_tet_complex.cpp
  test_improve_tet_quality.cpp
  test_improve_vertex_coloring.cpp
  test_interval_atan2.cpp
  test_interval_enclosure.cpp
  test_interval_mpfr.cpp
  test_interval_rounding.cpp
  test_interval_shadow.cpp
  test_io_histogram_svg.cpp
  test_io_malformed.cpp
  test_io_ply.cpp
  test_io_points_file.cpp
  test_io_roundtrip.cpp
  test_io_stl_binary.cpp
  test_lattice_exact_tet.cpp
  test_lattice_lattices.cpp
  test_lattice_lemmas.cpp
  test_lattice_reports.cpp
  test_lattice_table41.cpp
  test_lattice_theorem14.cpp
  test_mesh_quality.cpp
  test_parallel_codec.cpp
  test_parallel_map_indexed.cpp
  test_parallel_round_failure.cpp
  test_parallel_thread_team.cpp
  test_parallel_work_source.cpp
  test_refine_cli.cpp
  test_refine_dyadic_grid.cpp
  test_refine_exact_radicals.cpp
  test_refine_lattice_choice.cpp
  test_refine_lattice_refinement.cpp
  test_refine_quality_test.cpp
  test_scheme.cpp
  test_scheme_prover.cpp
  test_shapes.cpp
  test_stencil_table.cpp
  test_stuffing_matrix.cpp
  test_surface_graded_grid.cpp
  test_surface_graded_kuhn.cpp
  test_surface_graded_pinch.cpp
  test_surface_graded_replay.cpp
  test_surface_graded_size_field.cpp
  test_surface_graded_stuffer.cpp
  test_surface_patches.cpp
  test_table32_graded.cpp
  test_table32_mutations.cpp
  test_table32_reference.cpp
  test_triangle_surface.cpp
  test_uniform_stuffer.cpp
  test_warping_rule.cpp)
target_link_libraries(certimesh-tests PRIVATE certimesh_api certimesh_reports certimesh_verifier certimesh_surface_graded certimesh_meshers GTest::gtest GTest::gtest_main)
target_compile_definitions(certimesh-tests PRIVATE
  CERTIMESH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  CERTIMESH_CLI="$<TARGET_FILE:certimesh>"
  CERTIMESH_CHECK="$<TARGET_FILE:certimesh-check>"
  CERTIMESH_CERT_MUTATE="$<TARGET_FILE:certimesh-cert-mutate>"
  CERTIMESH_TEST_CACHE="${CMAKE_CURRENT_BINARY_DIR}/cache")
add_dependencies(certimesh-tests certimesh certimesh-check certimesh-cert-mutate)
# Sanitized, the test sources (not the libraries they test) compile at CERTIMESH_SANITIZE_TESTS_OPT:
# they are most of the build's objects and little of its run time (README.md, "Tests").
set(CERTIMESH_SANITIZE_TESTS_OPT "-O1" CACHE STRING "Optimisation flag of the test sources in the CERTIMESH_SANITIZE build")
if(CERTIMESH_SANITIZE)
  target_compile_options(certimesh-tests PRIVATE ${CERTIMESH_SANITIZE_TESTS_OPT})
endif()
# Timeouts catch hangs, not slowness: sanitized, the same work costs 2-10x its Release CPU
# (tests/support_sanitized_scale.hpp), and on a loaded machine more, so every timeout below is
# multiplied by CERTIMESH_TEST_TIMEOUT_SCALE (3 in the CERTIMESH_SANITIZE build, else 1).
if(CERTIMESH_SANITIZE)
  set(certimesh_default_timeout_scale 3)
else()
  set(certimesh_default_timeout_scale 1)
endif()
set(CERTIMESH_TEST_TIMEOUT_SCALE ${certimesh_default_timeout_scale} CACHE STRING "Factor on every test's TIMEOUT (default 3 sanitized, 1 otherwise)")
function(certimesh_timeout out seconds)
  math(EXPR scaled "${seconds} * ${CERTIMESH_TEST_TIMEOUT_SCALE}")
  set(${out} ${scaled} PARENT_SCOPE)
endfunction()
certimesh_timeout(t60 60)
certimesh_timeout(t120 120)
certimesh_timeout(t600 600)
certimesh_timeout(t900 900)
gtest_discover_tests(certimesh-tests TEST_LIST certimesh_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT ${t900})
# Labels fast / slow / proof / cli by test name (ctest -L fast: the edit-test loop).
set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_SOURCE_DIR}/labels.cmake)
# The sanitizer build's runtime options, on every test (and so on every certimesh,
# certimesh-check and certimesh-cert-mutate process a test starts): any ASan, LSan or UBSan
# finding exits with 99, a code no test expects (ASan's and UBSan's default, 1, is the
# "proof failed" code the rejection tests assert); leaks are checked, with only the
# library-internal ones of sanitizer.supp suppressed; UBSan prints the stack.
if(CERTIMESH_SANITIZE)
  set(certimesh_asan_options "detect_leaks=1:halt_on_error=1:exitcode=99:abort_on_error=0:strict_string_checks=1:check_initialization_order=1")
  set(certimesh_sanitizer_env
    "ASAN_OPTIONS=${certimesh_asan_options}"
    "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/sanitizer.supp:print_suppressions=0"
    "UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1:exitcode=99")
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/sanitizer_env.cmake
    "foreach(test IN LISTS certimesh_tests)\n  set_tests_properties(\"\${test}\" PROPERTIES ENVIRONMENT \"${certimesh_sanitizer_env}\")\nendforeach()\n")
  set_property(DIRECTORY APPEND PROPERTY TEST_INCLUDE_FILES ${CMAKE_CURRENT_BINARY_DIR}/sanitizer_env.cmake)
  # The same options for a sanitized program run outside CTest (`make asan-core-test` checks a
  # certificate with the sanitized certimesh-check): `. build-asan/tests/sanitizer_env.sh`.
  list(TRANSFORM certimesh_sanitizer_env PREPEND "export " OUTPUT_VARIABLE certimesh_sanitizer_exports)
  list(JOIN certimesh_sanitizer_exports "\n" certimesh_sanitizer_exports)
  file(WRITE ${CMAKE_CURRENT_BINARY_DIR}/sanitizer_env.sh "${certimesh_sanitizer_exports}\n")
endif()

# certimesh-cert-mutate: edits a real certificate for the checker's mutation tests.
add_executable(certimesh-cert-mutate certificate_mutate.cpp)
target_link_libraries(certimesh-cert-mutate PRIVATE certimesh_check certimesh_verifier)

# With MPI (CERTIMESH_HAVE_MPI): the layer's rounds on 2 ranks, ranks that leave early
# (the exit code every rank agrees on, no rank left waiting: TIMEOUT), the Table 3.2
# proofs and the α search byte-identical for 1 process, 2 ranks and 2 threads, and the
# certificate byte-identical for 1 process and 2 ranks. `--oversubscribe`: 2 ranks
# on any machine; `--allow-run-as-root`: CI runs as root; the OMPI_MCA variables keep
# Open MPI working in containers (no cross-memory attach; more ranks than cores).
if(CERTIMESH_HAVE_MPI)
  add_executable(certimesh-mpi-tests test_parallel_distributed_round.cpp)
  target_link_libraries(certimesh-mpi-tests PRIVATE certimesh_parallel GTest::gtest)
  set(mpirun ${MPIEXEC_EXECUTABLE} --oversubscribe --allow-run-as-root)
  set(mpi_env OMPI_MCA_btl_vader_single_copy_mechanism=none OMPI_MCA_rmaps_base_oversubscribe=1)
  # Sanitized, every rank runs with the sanitizer options: the MPI tests carry them like the
  # others, and mpirun exports them to its ranks by name (-x), on every node. Open MPI leaves
  # its own allocations at exit (sanitizer.supp names its libraries); fast_unwind_on_malloc=0
  # so that a leak's stack reaches those libraries' frames (the frame-pointer unwinder stops in
  # the first library built without frame pointers) and the suppression can see them.
  if(CERTIMESH_SANITIZE)
    list(APPEND mpi_env ${certimesh_sanitizer_env})
    list(TRANSFORM mpi_env REPLACE "^ASAN_OPTIONS=.*" "ASAN_OPTIONS=${certimesh_asan_options}:fast_unwind_on_malloc=0")
    list(APPEND mpirun -x ASAN_OPTIONS -x LSAN_OPTIONS -x UBSAN_OPTIONS)
  endif()
  add_test(NAME mpi.rounds_on_2_ranks COMMAND ${mpirun} ${MPIEXEC_NUMPROC_FLAG} 2 $<TARGET_FILE:certimesh-mpi-tests>)
  add_test(NAME mpi.rounds_in_1_process COMMAND $<TARGET_FILE:certimesh-mpi-tests>)
  set_tests_properties(mpi.rounds_on_2_ranks mpi.rounds_in_1_process PROPERTIES LABELS mpi TIMEOUT ${t120} ENVIRONMENT "${mpi_env}")
  # scenario:exit code of the run
  foreach(scenario last-rank-fails:2 root-fails:1 last-rank-returns-0:3)
    string(REPLACE ":" ";" parts ${scenario})
    list(GET parts 0 name)
    list(GET parts 1 code)
    add_test(NAME mpi.stop.${name}
             COMMAND bash -c "\"$@\"; echo \"mpirun exit code $?\"" _ ${mpirun} ${MPIEXEC_NUMPROC_FLAG} 2 $<TARGET_FILE:certimesh-mpi-tests> --scenario ${name})
    # Every rank ends with the agreed code, and so does mpirun.
    set_tests_properties(mpi.stop.${name} PROPERTIES LABELS mpi TIMEOUT ${t60} ENVIRONMENT "${mpi_env}"
                         PASS_REGULAR_EXPRESSION "mpirun exit code ${code}" FAIL_REGULAR_EXPRESSION "rank [0-9]+: exit code [^${code}]")
  endforeach()
  add_test(NAME mpi.stop.last-rank-crashes
           COMMAND bash -c "\"$@\"; echo \"mpirun exit code $?\"" _ ${mpirun} ${MPIEXEC_NUMPROC_FLAG} 2 $<TARGET_FILE:certimesh-mpi-tests> --scenario last-rank-crashes)
  set_tests_properties(mpi.stop.last-rank-crashes PROPERTIES LABELS mpi TIMEOUT ${t60} ENVIRONMENT "${mpi_env}" PASS_REGULAR_EXPRESSION "mpirun exit code [1-9]")
  # A sanitizer finding in a rank reaches mpirun's exit code: 99 is ASAN_OPTIONS' code, so
  # this fails if the options did not reach the rank (ASan's own code is 1) or mpirun lost it.
  if(CERTIMESH_SANITIZE)
    add_test(NAME mpi.stop.last-rank-sanitizer-finding
             COMMAND bash -c "out=$(\"$@\" 2>&1); code=$?; echo \"$out\"; grep -q 'ERROR: AddressSanitizer: heap-buffer-overflow' <<<\"$out\" && found=yes; echo \"overflow reported: \${found:-no}, mpirun exit code $code\"" _ ${mpirun} ${MPIEXEC_NUMPROC_FLAG} 2 $<TARGET_FILE:certimesh-mpi-tests> --scenario last-rank-sanitizer-finding)
    set_tests_properties(mpi.stop.last-rank-sanitizer-finding PROPERTIES LABELS mpi TIMEOUT ${t60} ENVIRONMENT "${mpi_env}"
                         PASS_REGULAR_EXPRESSION "overflow reported: yes, mpirun exit code 99")
  endif()
  add_test(NAME mpi.table32_identical_for_ranks_and_threads
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_table32_identical.sh $<TARGET_FILE:certimesh> ${mpirun})
  set_tests_properties(mpi.table32_identical_for_ranks_and_threads PROPERTIES LABELS mpi TIMEOUT ${t600} ENVIRONMENT "${mpi_env}")
  add_test(NAME mpi.certificate_identical_for_ranks
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_certificate_identical.sh $<TARGET_FILE:certimesh> $<TARGET_FILE:certimesh-check> ${mpirun})
  set_tests_properties(mpi.certificate_identical_for_ranks PROPERTIES LABELS "mpi;slow" COST 100 TIMEOUT ${t900} ENVIRONMENT "${mpi_env}")
  add_test(NAME mpi.search_alpha_identical_for_ranks_and_threads
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/mpi_search_alpha_identical.sh $<TARGET_FILE:certimesh> ${mpirun})
  set_tests_properties(mpi.search_alpha_identical_for_ranks_and_threads PROPERTIES LABELS "mpi;slow" COST 100 TIMEOUT ${t900} ENVIRONMENT "${mpi_env}")
endif()
