# The strut-braced wing (seed chapters 2, 3.9, 5): the parametric aircraft, the model generator
# (beam model, lifting surfaces, splines, detailed wing box), the reference analysis, the
# aircraft as a study model (its parameters and outputs) and its FAR 25.629 flutter boundary. Sources
# join the list as they land.
set(_sbw_sources "")
foreach(f configuration.cpp generator.cpp detailed_box.cpp reference_analysis.cpp keldysh.cpp buckling_study.cpp study_model.cpp flutter_envelope.cpp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
    list(APPEND _sbw_sources ${f})
  endif()
endforeach()
if(_sbw_sources)
  brace_add_module(sbw
    SOURCES ${_sbw_sources}
    DEPENDS core geometry section structure aero aeroelastic study
    PUBLIC_LIBS Eigen3::Eigen)
endif()
