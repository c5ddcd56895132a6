# certimesh_parallel: rounds of independent work items shared over the threads of this
# process and, when built with MPI and started by mpirun, over every rank (dynamic load
# balancing, results by index). Without MPI it is the thread pool alone.
add_library(certimesh_parallel STATIC
  map_indexed.cpp
  round_failure.cpp
  session.cpp
  thread_team.cpp)
target_link_libraries(certimesh_parallel PUBLIC certimesh_geometry Threads::Threads)
if(CERTIMESH_HAVE_MPI)
  target_sources(certimesh_parallel PRIVATE
    distributed_round.cpp
    mpi_master.cpp
    mpi_shared_counter.cpp
    mpi_world.cpp)
  # OMPI_SKIP_MPICXX / MPICH_SKIP_MPICXX: the C API only (the C++ bindings are deprecated).
  target_compile_definitions(certimesh_parallel PRIVATE CERTIMESH_HAVE_MPI=1 OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
  target_link_libraries(certimesh_parallel PRIVATE MPI::MPI_CXX)
else()
  target_compile_definitions(certimesh_parallel PRIVATE CERTIMESH_HAVE_MPI=0)
endif()
