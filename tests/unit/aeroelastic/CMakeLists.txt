foreach(name atmosphere spline modal_model generalized_forces gaf_interpolation flutter flutter_k flutter_pk flutter_g
             mode_tracking divergence trim flutter_metrics)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.cpp AND TARGET brace_aeroelastic)
    brace_add_test(aeroelastic_${name} SOURCES test_${name}.cpp LIBS brace::aeroelastic LABELS unit)
  endif()
endforeach()
