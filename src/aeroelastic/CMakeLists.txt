# The coupling of structure and aerodynamics: splines, generalized aerodynamic forces, flutter,
# divergence, trim. Sources join the list as they land.
set(_aeroelastic_sources "")
foreach(f atmosphere.cpp spline.cpp modal_model.cpp generalized_forces.cpp flutter.cpp flutter_k.cpp flutter_pk.cpp
          flutter_g.cpp mode_tracking.cpp divergence.cpp trim.cpp flutter_metrics.cpp flutter_chain.cpp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
    list(APPEND _aeroelastic_sources ${f})
  endif()
endforeach()
if(_aeroelastic_sources)
  brace_add_module(aeroelastic
    SOURCES ${_aeroelastic_sources}
    DEPENDS core geometry structure aero
    PUBLIC_LIBS Eigen3::Eigen
    PRIVATE_LIBS OpenMP::OpenMP_CXX fmt::fmt)
endif()
