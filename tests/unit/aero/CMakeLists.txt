brace_add_test(aero_vortex SOURCES test_vortex.cpp LIBS brace::aero LABELS unit)
brace_add_test(aero_vortex_lattice SOURCES test_vortex_lattice.cpp LIBS brace::aero LABELS unit)
foreach(name kernel doublet_lattice doublet_point seed_doublet_lattice strip_theory unsteady_loads unsteady_method)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/test_${name}.cpp)
    brace_add_test(aero_${name} SOURCES test_${name}.cpp LIBS brace::aero LABELS unit)
  endif()
endforeach()
# the batched kernel is private to brace_aero (src/aero/detail): its header from src/, Highway for
# running the check on every instruction set compiled in
brace_add_test(aero_kernel_batch SOURCES test_kernel_batch.cpp LIBS brace::aero hwy::hwy LABELS unit)
target_include_directories(aero_kernel_batch PRIVATE ${PROJECT_SOURCE_DIR}/src)
