# The proof engine. Every translation unit here is compiled so that the compiler honours
# the dynamic rounding mode (-frounding-math) and never contracts a*b+c into an FMA.
file(GLOB_RECURSE VERIFIER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
if(VERIFIER_SOURCES)
  add_library(certimesh_verifier STATIC ${VERIFIER_SOURCES})
  target_compile_options(certimesh_verifier PUBLIC -frounding-math)
  target_link_libraries(certimesh_verifier PUBLIC certimesh_cases certimesh_meshers PkgConfig::MPFR PkgConfig::GMP)
else()
  add_library(certimesh_verifier INTERFACE)
  target_compile_options(certimesh_verifier INTERFACE -frounding-math)
  target_link_libraries(certimesh_verifier INTERFACE certimesh_cases certimesh_meshers PkgConfig::MPFR PkgConfig::GMP)
endif()
