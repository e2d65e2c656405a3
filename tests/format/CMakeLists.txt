# Tests of nav::format, tagged [format]. Each area of work keeps its own fragment here (*.cmake), so that
# parallel work never edits one list: a fragment calls nav_add_test(...).
file(GLOB nav_test_fragments CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cmake)
list(SORT nav_test_fragments)
foreach(fragment IN LISTS nav_test_fragments)
  include(${fragment})
endforeach()
