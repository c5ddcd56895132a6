find_package(benchmark REQUIRED)
# certimesh-bench: the Google Benchmark drivers (throughput of stuffing, refinement, the
# readers and the proofs); not run as tests. `make bench` runs it.
add_executable(certimesh-bench
  bench_alpha_search.cpp
  bench_inputs.cpp
  bench_lattice.cpp
  bench_refine.cpp
  bench_stuffing.cpp
  bench_table32.cpp)
target_link_libraries(certimesh-bench PRIVATE certimesh_reports certimesh_verifier certimesh_meshers benchmark::benchmark benchmark::benchmark_main)
add_subdirectory(peers)
