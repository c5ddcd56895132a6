# certimesh_reports: the writers of the proof reports (JSON and Markdown of Table 3.2, its
# graded variant, Table 4.1, Lemmas 11-12 and Theorem 14); the committed reference outputs
# live beside them. Depends on the verifier, never the other way round.
add_library(certimesh_reports STATIC
  alpha_pareto_plot.cpp
  lattice_report.cpp
  table32_graded_report.cpp
  table32_report.cpp
  theorem14_report.cpp)
target_link_libraries(certimesh_reports PUBLIC certimesh_verifier)
