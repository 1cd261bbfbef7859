cmake_minimum_required(VERSION 3.20)
project(brace VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Aeroelastic analysis of strut-braced and conventional wings")

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

set(BRACE_TOP_LEVEL OFF)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(BRACE_TOP_LEVEL ON)
endif()
option(BRACE_BUILD_TESTS "Build the tests" ${BRACE_TOP_LEVEL})
option(BRACE_BUILD_BENCH "Build the benchmarks" ${BRACE_TOP_LEVEL})
option(BRACE_BUILD_APPS "Build the brace command-line tool" ON)
option(BRACE_BUILD_PYTHON "Build the Python module (python/: pybind11, needs /usr/bin/python3 with numpy)" ${BRACE_TOP_LEVEL})
option(BRACE_FUZZ "Build the fuzz targets (fuzz/: libFuzzer with clang, a corpus replay driver otherwise)" OFF)

find_package(Eigen3 3.4 REQUIRED CONFIG)
find_package(Spectra REQUIRED CONFIG)
find_package(fmt REQUIRED CONFIG)
find_package(yaml-cpp REQUIRED CONFIG)
find_package(nlohmann_json 3.10 REQUIRED CONFIG)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Boost 1.74 REQUIRED)  # header-only: Boost.Math special functions (Bessel)
find_package(Ceres 2.1 REQUIRED CONFIG)  # bounded nonlinear least squares: model updating (study/calibration.hpp)
find_package(hwy 1.0 REQUIRED CONFIG)  # Highway: SIMD with run-time dispatch (the batched kernel, aero/detail/kernel_batch.cpp)
# Dense linear algebra: Eigen dispatches its products to BLAS and its dense factorisations
# to LAPACK(E) (OpenBLAS). Project-wide, so that every translation unit sees the same Eigen.
set(BLA_VENDOR OpenBLAS)
find_package(BLAS REQUIRED)
find_package(LAPACK REQUIRED)
find_library(BRACE_LAPACKE_LIBRARY NAMES lapacke REQUIRED)
if(BRACE_BUILD_APPS)
  find_package(CLI11 REQUIRED CONFIG)
endif()

# Warnings live on a private interface target, so consumers do not inherit them.
add_library(brace_warnings INTERFACE)
target_compile_options(brace_warnings INTERFACE -Wall -Wextra -Wpedantic -Wshadow
                       -Wnon-virtual-dtor -Wconversion -Wno-sign-conversion)

add_library(brace_linalg INTERFACE)
target_compile_definitions(brace_linalg INTERFACE EIGEN_USE_BLAS EIGEN_USE_LAPACKE)
target_link_libraries(brace_linalg INTERFACE ${BRACE_LAPACKE_LIBRARY} LAPACK::LAPACK BLAS::BLAS)
install(TARGETS brace_linalg EXPORT braceTargets)

include(GNUInstallDirs)
include(cmake/BraceModule.cmake)

configure_file(cmake/version.hpp.in ${PROJECT_BINARY_DIR}/generated/brace/core/version.hpp @ONLY)

add_subdirectory(src)
if(BRACE_BUILD_APPS)
  add_subdirectory(apps/brace)
endif()
if(BRACE_BUILD_PYTHON AND EXISTS ${PROJECT_SOURCE_DIR}/python/CMakeLists.txt)
  add_subdirectory(python)
endif()
if(BRACE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(BRACE_FUZZ AND EXISTS ${PROJECT_SOURCE_DIR}/fuzz/CMakeLists.txt)
  add_subdirectory(fuzz)
endif()
if(BRACE_BUILD_BENCH)
  find_package(benchmark QUIET CONFIG)
  if(benchmark_FOUND AND EXISTS ${PROJECT_SOURCE_DIR}/bench/CMakeLists.txt)
    add_subdirectory(bench)
  endif()
endif()

# Formatting and static analysis targets.
find_program(CLANG_FORMAT clang-format)
find_program(CLANG_TIDY clang-tidy)
file(GLOB_RECURSE BRACE_ALL_SOURCES CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/include/*.hpp ${PROJECT_SOURCE_DIR}/src/*.cpp
     ${PROJECT_SOURCE_DIR}/src/*.hpp ${PROJECT_SOURCE_DIR}/apps/*.cpp
     ${PROJECT_SOURCE_DIR}/apps/*.hpp ${PROJECT_SOURCE_DIR}/tests/*.cpp
     ${PROJECT_SOURCE_DIR}/bench/*.cpp)
if(CLANG_FORMAT)
  add_custom_target(format COMMAND ${CLANG_FORMAT} -i ${BRACE_ALL_SOURCES}
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} COMMENT "clang-format -i")
  add_custom_target(format-check COMMAND ${CLANG_FORMAT} --dry-run --Werror ${BRACE_ALL_SOURCES}
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} COMMENT "clang-format check")
endif()
if(CLANG_TIDY)
  file(GLOB_RECURSE BRACE_LIB_SOURCES CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/*.cpp)
  add_custom_target(tidy COMMAND ${CLANG_TIDY} -p ${PROJECT_BINARY_DIR} --quiet ${BRACE_LIB_SOURCES}
                    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR} COMMENT "clang-tidy")
endif()

# Exported package: find_package(brace) gives brace::core, brace::structure, ...
include(CMakePackageConfigHelpers)
write_basic_package_version_file(${PROJECT_BINARY_DIR}/braceConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
get_property(BRACE_STUDY_WITH_MPI GLOBAL PROPERTY BRACE_STUDY_WITH_MPI)
if(NOT BRACE_STUDY_WITH_MPI)
  set(BRACE_STUDY_WITH_MPI OFF)
endif()
configure_package_config_file(cmake/braceConfig.cmake.in ${PROJECT_BINARY_DIR}/braceConfig.cmake
                              INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/brace)
install(DIRECTORY include/brace DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(FILES ${PROJECT_BINARY_DIR}/generated/brace/core/version.hpp
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/brace/core)
install(EXPORT braceTargets NAMESPACE brace:: DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/brace)
install(FILES ${PROJECT_BINARY_DIR}/braceConfig.cmake ${PROJECT_BINARY_DIR}/braceConfigVersion.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/brace)
