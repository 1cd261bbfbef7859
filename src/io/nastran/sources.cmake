# NASTRAN bulk-data interface (included from src/io/CMakeLists.txt). A source is compiled when
# it exists, so parts can land one at a time.
foreach(name lexer value control bulk_reader bulk_data reader writer punch op4 translate solve deck_results summary export)
  if(EXISTS ${CMAKE_CURRENT_LIST_DIR}/${name}.cpp)
    target_sources(brace_io PRIVATE ${CMAKE_CURRENT_LIST_DIR}/${name}.cpp)
  endif()
endforeach()
