# libnavbake_runtime.so: navbake's C API (include/nav/c/navbake.h) over nav::runtime and
# nav::crowd, for engines and languages that cannot link C++ (docs/c-api.md). Only the nav_*
# functions are exported: the C API's own objects compile with hidden visibility (NAV_API marks
# the exports) and every symbol of the static libraries linked in (nav::runtime, nav::crowd,
# nav::format, everything PIC) is kept local with --exclude-libs; abi/exports.map keeps local what
# libstdc++'s headers give default visibility (std typeinfo). tests/c_api/abi_check.cmake
# compares the exported list with abi/symbols.txt. SOVERSION is the ABI version
# (NAV_ABI_VERSION in the header), VERSION the project's.
file(STRINGS ${CMAKE_CURRENT_SOURCE_DIR}/include/nav/c/navbake.h nav_abi_line REGEX "^#define NAV_ABI_VERSION ")
string(REGEX REPLACE "^#define NAV_ABI_VERSION ([0-9]+)u?.*$" "\\1" NAV_ABI_VERSION "${nav_abi_line}")
if(NOT NAV_ABI_VERSION MATCHES "^[0-9]+$")
  message(FATAL_ERROR "navbake: cannot read NAV_ABI_VERSION from runtime/c_api/include/nav/c/navbake.h")
endif()
set(NAV_ABI_VERSION ${NAV_ABI_VERSION} CACHE INTERNAL "the C API's ABI version (navbake.h)")

add_library(navbake_runtime_shared SHARED
  src/c_api_support.cpp
  src/c_crowd.cpp
  src/c_doors.cpp
  src/c_mesh.cpp
  src/c_obstacles.cpp
  src/c_query.cpp
)
add_library(nav::runtime_shared ALIAS navbake_runtime_shared)
set_target_properties(navbake_runtime_shared PROPERTIES
  OUTPUT_NAME navbake_runtime
  EXPORT_NAME runtime_shared  # installed as nav::runtime_shared
  VERSION ${PROJECT_VERSION}
  SOVERSION ${NAV_ABI_VERSION}
  C_VISIBILITY_PRESET hidden
  CXX_VISIBILITY_PRESET hidden
  VISIBILITY_INLINES_HIDDEN ON)
target_include_directories(navbake_runtime_shared PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_compile_definitions(navbake_runtime_shared PRIVATE NAV_C_API_BUILD)
target_link_libraries(navbake_runtime_shared PRIVATE nav::crowd nav::dynamic nav::runtime nav::format)
target_link_options(navbake_runtime_shared PRIVATE -Wl,--exclude-libs,ALL -Wl,--no-undefined
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/abi/exports.map)
set_property(TARGET navbake_runtime_shared APPEND PROPERTY LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/abi/exports.map)
if(NAV_SANITIZE)
  # The sanitizer runtimes are linked into the executables, not into the library.
  target_link_options(navbake_runtime_shared PRIVATE -Wl,--allow-shlib-undefined -Wl,-z,undefs)
endif()
nav_target_warnings(navbake_runtime_shared)
