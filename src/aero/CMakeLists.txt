# Sources of the unsteady methods join the list as they land (one concept per file).
set(_aero_sources vortex.cpp vortex_lattice.cpp kernel.cpp doublet_lattice.cpp theodorsen.cpp unsteady_method.cpp
                  detail/line_integrals.cpp detail/kernel_batch.cpp)
foreach(f doublet_point.cpp seed_doublet_lattice.cpp strip_theory.cpp unsteady_loads.cpp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
    list(APPEND _aero_sources ${f})
  endif()
endforeach()
brace_add_module(aero
  SOURCES ${_aero_sources}
  DEPENDS core geometry
  PUBLIC_LIBS Eigen3::Eigen
  PRIVATE_LIBS OpenMP::OpenMP_CXX Boost::headers hwy::hwy)
