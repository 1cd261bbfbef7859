# The built-in reference case is the example file, embedded at build time.
file(READ ${PROJECT_SOURCE_DIR}/examples/strut_braced_wing_frame.yaml BRACE_BUILTIN_EXAMPLE)
configure_file(builtin_example.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_example.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/examples/strut_braced_wing_frame.yaml)

add_executable(brace main.cpp cli_common.cpp cmd_run.cpp cmd_structure.cpp cmd_vlm.cpp cmd_unsteady.cpp cmd_flutter.cpp cmd_nastran.cpp cmd_export.cpp cmd_sbw.cpp)
# Commands that land with their modules (cmd_study.cpp: `brace study`, cmd_envelope.cpp: `brace envelope`,
# cmd_calibrate.cpp: `brace calibrate`).
foreach(cmd study envelope calibrate)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/cmd_${cmd}.cpp AND TARGET brace_study)
    target_sources(brace PRIVATE cmd_${cmd}.cpp)
    string(TOUPPER ${cmd} _upper)
    target_compile_definitions(brace PRIVATE BRACE_HAS_CMD_${_upper})
    target_link_libraries(brace PRIVATE brace::study)
  endif()
endforeach()
target_include_directories(brace PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(brace PRIVATE brace::io brace::structure brace::aero brace::aeroelastic brace::sbw CLI11::CLI11 fmt::fmt brace_warnings)
target_compile_definitions(brace PRIVATE BRACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
install(TARGETS brace RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
# `brace flutter` runs the plot script from <prefix>/share/brace when installed
install(FILES ${PROJECT_SOURCE_DIR}/scripts/plot_flutter.py ${PROJECT_SOURCE_DIR}/scripts/plot_study.py
              ${PROJECT_SOURCE_DIR}/scripts/plot_envelope.py DESTINATION ${CMAKE_INSTALL_DATADIR}/brace)
# the drawing of plot_flutter.py is brace.plot's (python/brace/plot.py), installed beside it
install(FILES ${PROJECT_SOURCE_DIR}/python/brace/plot.py DESTINATION ${CMAKE_INSTALL_DATADIR}/brace RENAME brace_plot.py)
