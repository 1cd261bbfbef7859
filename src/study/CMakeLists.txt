# Design studies (issue "design studies"): the parameterised-model interface (no aircraft here:
# the strut-braced wing registers itself from sbw), samples, the point runner (threads; MPI ranks
# when built with MPI), response surfaces, sensitivities, the FAR 25.335 / 25.629 envelope. Sources join the list as they land.
set(_study_sources "")
foreach(f model.cpp sampling.cpp study.cpp runner.cpp results.cpp response_surface.cpp sensitivity.cpp envelope.cpp
          calibration.cpp)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${f})
    list(APPEND _study_sources ${f})
  endif()
endforeach()
if(_study_sources)
  brace_add_module(study
    SOURCES ${_study_sources}
    DEPENDS core geometry section structure aero aeroelastic
    PUBLIC_LIBS Eigen3::Eigen OpenMP::OpenMP_CXX
    PRIVATE_LIBS Ceres::ceres)
  # Points across MPI ranks (mpirun -n N brace study FILE): optional, OpenMPI from Debian.
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/mpi_runner.cpp)
    find_package(MPI COMPONENTS CXX)
    if(MPI_FOUND)
      target_sources(brace_study PRIVATE mpi_runner.cpp)
      target_link_libraries(brace_study PUBLIC MPI::MPI_CXX)
      target_compile_definitions(brace_study PUBLIC BRACE_HAVE_MPI=1)
      set_property(GLOBAL PROPERTY BRACE_STUDY_WITH_MPI ON)  # braceConfig.cmake then finds MPI
    endif()
  endif()
endif()
