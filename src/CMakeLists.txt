# One target per module; the allowed dependencies are those of docs/ARCHITECTURE.md
# (core <- geometry <- {section, structure, aero} <- aeroelastic <- study <- sbw; io reads and
# writes all of them), checked by the CTest "architecture.include_rules".
foreach(module core geometry section structure aero aeroelastic study sbw io)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${module}/CMakeLists.txt)
    add_subdirectory(${module})
  endif()
endforeach()
