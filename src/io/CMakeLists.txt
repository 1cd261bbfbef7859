# By concern: yaml/ (the model file: readers, the flutter chain and the analysis plan of a model),
# results/ (JSON, CSV, VTK writers), calculix/, nastran/ (below), detail/ (private helpers).
set(_io_sources units.cpp detail/sha256.cpp detail/suggest.cpp
    yaml/yaml_input.cpp yaml/structure_yaml.cpp yaml/aero_yaml.cpp yaml/aeroelastic_yaml.cpp yaml/flutter_chain.cpp
    yaml/model_run.cpp
    results/results.cpp results/structure_results.cpp results/vtk.cpp results/unsteady_results.cpp
    results/flutter_results.cpp
    calculix/calculix.cpp)
set(_io_depends core structure geometry aero aeroelastic)
# The strut-braced wing and the studies in YAML (and their results) join as they land.
if(TARGET brace_sbw)
  list(APPEND _io_depends sbw)
  foreach(f yaml/sbw_yaml.cpp)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
      list(APPEND _io_sources ${f})
    endif()
  endforeach()
endif()
if(TARGET brace_study)
  list(APPEND _io_depends study)
  foreach(f yaml/study_yaml.cpp results/study_results.cpp results/envelope_results.cpp)
    if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
      list(APPEND _io_sources ${f})
    endif()
  endforeach()
endif()
brace_add_module(io
  SOURCES ${_io_sources}
  DEPENDS ${_io_depends}
  PUBLIC_LIBS yaml-cpp nlohmann_json::nlohmann_json
  PRIVATE_LIBS fmt::fmt)

# The NASTRAN bulk-data interface lives in its own folder and adds its sources here.
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/nastran/sources.cmake)
  include(${CMAKE_CURRENT_SOURCE_DIR}/nastran/sources.cmake)
endif()
