# Fails when a module includes a header of a module it may not depend on
# (docs/ARCHITECTURE.md, "Module dependencies"). Run as: cmake -DSOURCE_DIR=... -P this.
set(allowed_core "core")
set(allowed_geometry "core;geometry")
set(allowed_section "core;geometry;section")
set(allowed_structure "core;geometry;structure")
set(allowed_aero "core;geometry;aero")
set(allowed_aeroelastic "core;geometry;section;structure;aero;aeroelastic")
# study knows no aircraft: it varies a study::ParameterisedModel; sbw registers the strut-braced
# wing with it (brace/sbw/study_model.hpp), so sbw depends on study and not the reverse.
set(allowed_study "core;geometry;section;structure;aero;aeroelastic;study")
set(allowed_sbw "core;geometry;section;structure;aero;aeroelastic;study;sbw")
set(allowed_io "core;geometry;section;structure;aero;aeroelastic;study;sbw;io")
set(violations "")
foreach(module core geometry section structure aero aeroelastic study sbw io)
  file(GLOB_RECURSE files ${SOURCE_DIR}/include/brace/${module}/*.hpp
       ${SOURCE_DIR}/src/${module}/*.cpp ${SOURCE_DIR}/src/${module}/*.hpp)
  foreach(f IN LISTS files)
    file(STRINGS ${f} lines REGEX "^[ \t]*#[ \t]*include[ \t]*[<\"]brace/")
    foreach(line IN LISTS lines)
      string(REGEX MATCH "brace/([a-z_]+)/" m "${line}")
      set(target ${CMAKE_MATCH_1})
      list(FIND allowed_${module} ${target} found)
      if(found EQUAL -1)
        file(RELATIVE_PATH rel ${SOURCE_DIR} ${f})
        if(module STREQUAL "study" AND target STREQUAL "sbw")
          list(APPEND violations "${rel}: study knows no aircraft: implement study::ParameterisedModel in the aircraft's module instead (${line})")
        else()
          list(APPEND violations "${rel}: module '${module}' may not include '${target}' (${line})")
        endif()
      endif()
    endforeach()
  endforeach()
endforeach()

# One chain (docs/ARCHITECTURE.md, "The data path of a flutter run"): Q(k) is assembled from
# D(k) only by aeroelastic/flutter_chain.cpp, the influence matrices of a method are made only
# by aero/unsteady_method.cpp's factory (or inside aero), and the matched-Mach loop exists once.
# A front end (src/io, src/sbw, src/study, apps, python) that calls these steps itself breaks it.
set(chain_calls "generalized_aerodynamic_forces\\(;doublet_lattice_aic_set\\(;seed_doublet_lattice_aic\\(;seed_doublet_lattice_aic_set\\(;doublet_point_aic\\(;doublet_point_aic_set\\(;doublet_hybrid_aic\\(;doublet_hybrid_aic_set\\(;strip_theory_loads\\(;mach_history\\.emplace_back")
file(GLOB_RECURSE front_ends ${SOURCE_DIR}/src/io/*.cpp ${SOURCE_DIR}/src/sbw/*.cpp ${SOURCE_DIR}/src/study/*.cpp
     ${SOURCE_DIR}/src/aeroelastic/*.cpp ${SOURCE_DIR}/apps/*.cpp)
# the chain itself, and the definitions of the steps
set(chain_home "src/aeroelastic/flutter_chain.cpp;src/aeroelastic/modal_model.cpp")
foreach(f IN LISTS front_ends)
  file(RELATIVE_PATH rel ${SOURCE_DIR} ${f})
  list(FIND chain_home ${rel} home)
  if(NOT home EQUAL -1)
    continue()
  endif()
  file(STRINGS ${f} lines)
  foreach(pattern IN LISTS chain_calls)
    foreach(line IN LISTS lines)
      if(line MATCHES "${pattern}" AND NOT line MATCHES "^[ \t]*//")
        list(APPEND violations "${rel}: assembles a step of the flutter chain itself ('${pattern}'): call aeroelastic/flutter_chain.hpp (${line})")
      endif()
    endforeach()
  endforeach()
endforeach()

if(violations)
  list(JOIN violations "\n" msg)
  message(FATAL_ERROR "include rules broken:\n${msg}")
endif()
message(STATUS "include rules hold; the flutter chain is assembled in src/aeroelastic/flutter_chain.cpp only")
