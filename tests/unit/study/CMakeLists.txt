# One test per source of the study module; extra.cmake (optional) adds the MPI and CLI cases.
# model, sampling, response_surface and envelope use the study layer alone (model: a toy
# analytic model through the runner, the proof that study knows no aircraft); study, runner,
# and results run it with the strut-braced wing's study model (sbw/study_model.hpp).
foreach(name model sampling study runner results response_surface sensitivity envelope atmosphere_table
             calibration)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.cpp AND TARGET brace_study)
    if(name MATCHES "^(study|runner|results)$")
      brace_add_test(study_${name} SOURCES test_${name}.cpp LIBS brace::study brace::sbw LABELS unit)
    else()
      brace_add_test(study_${name} SOURCES test_${name}.cpp LIBS brace::study LABELS unit)
    endif()
    target_compile_definitions(study_${name} PRIVATE BRACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endforeach()
include(${CMAKE_CURRENT_SOURCE_DIR}/extra.cmake OPTIONAL)
