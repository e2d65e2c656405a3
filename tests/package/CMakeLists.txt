# Package tests (label "package": ctest -L package). package.install installs this build tree
# into a prefix below the build directory; the others build small consumers against it the
# ways README's "Using navbake in a game" says work (package_test.sh runs each step).
# Sanitizer trees skip them: the consumers would need the sanitizer runtime, and the tests check
# packaging, not memory.
if(NAV_SANITIZE)
  return()
endif()
find_program(NAV_PKG_CONFIG_EXECUTABLE NAMES pkg-config pkgconf)
if(NOT NAV_PKG_CONFIG_EXECUTABLE)
  message(FATAL_ERROR "navbake: pkg-config not found. Install it with: apt-get install pkg-config")
endif()
if(TARGET nav_bake)
  set(nav_package_bake ON)
else()
  set(nav_package_bake OFF)
endif()

# What package_test.sh reads: the trees, the tools and compilers of this build, and the .nav the
# runtime consumers run on (the golden v1 file: four tiles, a path across them).
set(nav_package_environment
  NAV_SOURCE_DIR=${PROJECT_SOURCE_DIR}
  NAV_BINARY_DIR=${PROJECT_BINARY_DIR}
  NAV_PACKAGE_WORK=${CMAKE_CURRENT_BINARY_DIR}
  NAV_CMAKE=${CMAKE_COMMAND}
  NAV_GENERATOR=${CMAKE_GENERATOR}
  NAV_MAKE_PROGRAM=${CMAKE_MAKE_PROGRAM}
  NAV_CC=${CMAKE_C_COMPILER}
  NAV_CXX=${CMAKE_CXX_COMPILER}
  NAV_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}
  NAV_PKG_CONFIG=${NAV_PKG_CONFIG_EXECUTABLE}
  NAV_BAKE=${nav_package_bake}
  NAV_TEST_NAV=${PROJECT_SOURCE_DIR}/tests/format/golden/v1.nav)

# nav_add_package_test(STEP): package.STEP, run by package_test.sh STEP.
function(nav_add_package_test step)
  add_test(NAME package.${step} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/package_test.sh ${step})
  set_tests_properties(package.${step} PROPERTIES
    LABELS package
    TIMEOUT 300
    ENVIRONMENT "${nav_package_environment}")
  if(step STREQUAL "install")
    set_tests_properties(package.${step} PROPERTIES FIXTURES_SETUP nav_package_prefix)
  else()
    set_tests_properties(package.${step} PROPERTIES FIXTURES_REQUIRED nav_package_prefix)
  endif()
endfunction()

nav_add_package_test(install)
nav_add_package_test(find_runtime)
if(nav_package_bake)
  nav_add_package_test(find_bake)
endif()
nav_add_package_test(find_errors)
nav_add_package_test(add_subdirectory)
nav_add_package_test(pkg_config)
nav_add_package_test(find_c)
nav_add_package_test(pkg_config_c)
