# Google Benchmark executables (added by the top-level CMakeLists when `benchmark` is found).
# Numbers are only meaningful with optimisation: configure with -DCMAKE_BUILD_TYPE=Release.
# Run them all and regenerate RESULTS.md with: bash bench/run.sh <build dir>
if(NOT CMAKE_BUILD_TYPE STREQUAL "Release")
  message(WARNING "brace benchmarks built with CMAKE_BUILD_TYPE='${CMAKE_BUILD_TYPE}', not Release")
endif()

foreach(name bench_beam_element bench_modes)
  add_executable(${name} ${name}.cpp)
  # tests/ for support/frames.hpp, the line-model builder the tests use.
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_libraries(${name} PRIVATE brace::structure benchmark::benchmark brace_warnings)
endforeach()

add_executable(bench_vlm bench_vlm.cpp)
target_link_libraries(bench_vlm PRIVATE brace::aero benchmark::benchmark brace_warnings)

add_executable(bench_dlm bench_dlm.cpp)
target_link_libraries(bench_dlm PRIVATE brace::aero OpenMP::OpenMP_CXX benchmark::benchmark brace_warnings)

if(TARGET brace_aeroelastic)
  add_executable(bench_flutter bench_flutter.cpp)
  target_link_libraries(bench_flutter PRIVATE brace::aeroelastic benchmark::benchmark brace_warnings)
endif()

add_executable(bench_nastran_reader bench_nastran_reader.cpp)
target_link_libraries(bench_nastran_reader PRIVATE brace::io benchmark::benchmark brace_warnings)
target_compile_definitions(bench_nastran_reader PRIVATE BRACE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

add_executable(bench_shell bench_shell.cpp)
target_link_libraries(bench_shell PRIVATE brace::structure benchmark::benchmark brace_warnings)

# The strut-braced wing: the detailed wing box (assembly, modes) and the reference chain by stage.
foreach(name bench_detailed_box bench_sbw bench_study)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${name}.cpp AND TARGET brace_sbw)
    add_executable(${name} ${name}.cpp)
    target_link_libraries(${name} PRIVATE brace::sbw benchmark::benchmark brace_warnings)
    if(name STREQUAL "bench_study" AND TARGET brace_study)
      target_link_libraries(${name} PRIVATE brace::study)
    endif()
  endif()
endforeach()
