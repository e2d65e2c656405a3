# Installs navbake as a CMake package and as pkg-config files, in two install components:
#   runtime  nav::format and nav::runtime, their headers, navbakeConfig.cmake,
#            navbakeConfigVersion.cmake, navbake-format.pc and navbake-runtime.pc; the shared
#            C API library libnavbake_runtime.so (nav::runtime_shared), nav/c/navbake.h and
#            navbake-runtime-shared.pc
#   bake     nav::bake, its headers and navbake-bake.pc (only when NAV_BUILD_BAKE is on)
# find_package(navbake COMPONENTS runtime) finds zstd and Threads and nothing of the baker
# (STYLE.md rule 11). What an installed package finds or requires for each library follows from
# the targets' own link lines through the table below: a new dependency of a navbake library
# must get a row there, or configure stops.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(NAV_CMAKE_PACKAGE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/navbake)
set(NAV_PKG_CONFIG_DIR ${CMAKE_INSTALL_LIBDIR}/pkgconfig)

# nav_package_dependency(ITEM [FIND args...] [PKG_CONFIG module] [PKG_CONFIG_LIBS flags...]):
# what ITEM, a library on a navbake target's link line, becomes in the installed package: the
# find_dependency() arguments that define it for CMake users and the pkg-config module or
# linker flags that provide it for pkg-config users.
function(nav_package_dependency item)
  cmake_parse_arguments(ARG "" "PKG_CONFIG" "FIND;PKG_CONFIG_LIBS" ${ARGN})
  string(MAKE_C_IDENTIFIER "${item}" id)
  set_property(GLOBAL PROPERTY nav_package_find_${id} "${ARG_FIND}")
  set_property(GLOBAL PROPERTY nav_package_pkg_config_${id} "${ARG_PKG_CONFIG}")
  set_property(GLOBAL PROPERTY nav_package_pkg_config_libs_${id} "${ARG_PKG_CONFIG_LIBS}")
  set_property(GLOBAL PROPERTY nav_package_known_${id} TRUE)
endfunction()

nav_package_dependency(nav::format PKG_CONFIG navbake-format)
nav_package_dependency(Threads::Threads FIND Threads PKG_CONFIG_LIBS -pthread)
nav_package_dependency(zstd::libzstd_shared FIND zstd PKG_CONFIG libzstd)
nav_package_dependency(zstd::libzstd_static FIND zstd PKG_CONFIG libzstd)
nav_package_dependency(assimp::assimp FIND assimp PKG_CONFIG assimp)
nav_package_dependency(embree FIND embree 3 PKG_CONFIG_LIBS -lembree3)  # Embree 3 ships no .pc
nav_package_dependency(Eigen3::Eigen FIND Eigen3 PKG_CONFIG eigen3)
nav_package_dependency(nlohmann_json::nlohmann_json FIND nlohmann_json PKG_CONFIG nlohmann_json)

# nav_package_link_items(target out): the libraries on `target`'s link line that reach its
# installed users (everything but $<BUILD_INTERFACE:...>), each checked against the table.
function(nav_package_link_items target out)
  get_target_property(libraries ${target} LINK_LIBRARIES)
  set(items "")
  foreach(item IN LISTS libraries)
    if(item MATCHES "^\\$<BUILD_INTERFACE:")
      continue()
    endif()
    string(MAKE_C_IDENTIFIER "${item}" id)
    get_property(known GLOBAL PROPERTY nav_package_known_${id})
    if(NOT known)
      message(FATAL_ERROR "navbake: ${target} links '${item}', which cmake/NavInstall.cmake "
                          "does not know: add a nav_package_dependency() row for it")
    endif()
    list(APPEND items "${item}")
  endforeach()
  set(${out} "${items}" PARENT_SCOPE)
endfunction()

# nav_package_find_arguments(out targets...): the find_dependency() argument strings ("zstd",
# "embree 3") the targets' installed users need, each once.
function(nav_package_find_arguments out)
  set(found "")
  foreach(target IN LISTS ARGN)
    nav_package_link_items(${target} items)
    foreach(item IN LISTS items)
      string(MAKE_C_IDENTIFIER "${item}" id)
      get_property(arguments GLOBAL PROPERTY nav_package_find_${id})
      if(arguments)
        string(REPLACE ";" " " arguments "${arguments}")
        list(APPEND found "${arguments}")
      endif()
    endforeach()
  endforeach()
  list(REMOVE_DUPLICATES found)
  set(${out} "${found}" PARENT_SCOPE)
endfunction()

# nav_install_pkg_config(target NAME name DESCRIPTION text COMPONENT component): writes and
# installs NAME.pc for the static library `target`. A static archive carries no record of what
# it links, so its dependencies go into Requires and Libs (not the .private fields): a plain
# `pkg-config --libs NAME` links.
function(nav_install_pkg_config target)
  cmake_parse_arguments(ARG "" "NAME;DESCRIPTION;COMPONENT" "" ${ARGN})
  nav_package_link_items(${target} items)
  set(requires "")
  set(libs "")
  foreach(item IN LISTS items)
    string(MAKE_C_IDENTIFIER "${item}" id)
    get_property(module GLOBAL PROPERTY nav_package_pkg_config_${id})
    get_property(flags GLOBAL PROPERTY nav_package_pkg_config_libs_${id})
    list(APPEND requires ${module})
    list(APPEND libs ${flags})
  endforeach()
  get_target_property(library ${target} OUTPUT_NAME)
  if(NOT library)
    set(library ${target})
  endif()
  list(REMOVE_DUPLICATES requires)
  list(REMOVE_DUPLICATES libs)
  string(REPLACE ";" ", " NAV_PC_REQUIRES "${requires}")
  list(PREPEND libs "-L\${libdir}" "-l${library}")
  string(REPLACE ";" " " NAV_PC_LIBS "${libs}")
  set(NAV_PC_NAME ${ARG_NAME})
  set(NAV_PC_DESCRIPTION "${ARG_DESCRIPTION}")
  configure_file(${PROJECT_SOURCE_DIR}/cmake/navbake.pc.in
                 ${PROJECT_BINARY_DIR}/pkgconfig/${ARG_NAME}.pc @ONLY)
  install(FILES ${PROJECT_BINARY_DIR}/pkgconfig/${ARG_NAME}.pc DESTINATION ${NAV_PKG_CONFIG_DIR}
          COMPONENT ${ARG_COMPONENT})
endfunction()

# The .pc files find the prefix from their own place (${pcfiledir}), so that the prefix chosen
# at install time (cmake --install --prefix) holds.
foreach(kind LIBDIR INCLUDEDIR)
  if(IS_ABSOLUTE "${CMAKE_INSTALL_${kind}}")
    set(NAV_PC_${kind} "${CMAKE_INSTALL_${kind}}")
  else()
    set(NAV_PC_${kind} "\${prefix}/${CMAKE_INSTALL_${kind}}")
  endif()
endforeach()
file(RELATIVE_PATH NAV_PC_PREFIX_FROM_PCFILEDIR /prefix/${NAV_PKG_CONFIG_DIR} /prefix)
string(REGEX REPLACE "/$" "" NAV_PC_PREFIX_FROM_PCFILEDIR "${NAV_PC_PREFIX_FROM_PCFILEDIR}")

# runtime
install(TARGETS nav_format nav_runtime EXPORT navbakeRuntimeTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime)
install(DIRECTORY format/include/ runtime/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
        COMPONENT runtime)
install(EXPORT navbakeRuntimeTargets NAMESPACE nav:: FILE navbakeRuntimeTargets.cmake
        DESTINATION ${NAV_CMAKE_PACKAGE_DIR} COMPONENT runtime)
nav_install_pkg_config(nav_format NAME navbake-format COMPONENT runtime
  DESCRIPTION "navbake's .nav container and tile codec (nav::format)")
nav_install_pkg_config(nav_runtime NAME navbake-runtime COMPONENT runtime
  DESCRIPTION "navbake's navmesh runtime: tiles, hot-swap, path queries (nav::runtime)")

# The shared C API library (runtime/c_api): its dependencies are its own NEEDED entries, so its
# .pc names only the library (-lnavbake_runtime) and the header's folder.
install(TARGETS navbake_runtime_shared EXPORT navbakeRuntimeTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime NAMELINK_COMPONENT runtime)
install(DIRECTORY runtime/c_api/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT runtime)
set(NAV_PC_NAME navbake-runtime-shared)
set(NAV_PC_DESCRIPTION "navbake's C API (nav/c/navbake.h) in the shared runtime library libnavbake_runtime.so")
set(NAV_PC_REQUIRES "")
set(NAV_PC_LIBS "-L\${libdir} -lnavbake_runtime")
configure_file(${PROJECT_SOURCE_DIR}/cmake/navbake.pc.in
               ${PROJECT_BINARY_DIR}/pkgconfig/navbake-runtime-shared.pc @ONLY)
install(FILES ${PROJECT_BINARY_DIR}/pkgconfig/navbake-runtime-shared.pc DESTINATION ${NAV_PKG_CONFIG_DIR}
        COMPONENT runtime)

# bake
if(TARGET nav_bake)
  install(TARGETS nav_bake EXPORT navbakeBakeTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT bake
          LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT bake)
  install(DIRECTORY bake/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT bake)
  install(EXPORT navbakeBakeTargets NAMESPACE nav:: FILE navbakeBakeTargets.cmake
          DESTINATION ${NAV_CMAKE_PACKAGE_DIR} COMPONENT bake)
  nav_install_pkg_config(nav_bake NAME navbake-bake COMPONENT bake
    DESCRIPTION "navbake's baker: level import, voxelization, navmesh tiles (nav::bake)")
endif()

# The package files. navbakeConfig.cmake finds the runtime's dependencies itself and the bake's
# only when the bake component is asked for.
nav_package_find_arguments(runtime_dependencies nav_format nav_runtime)
set(NAV_RUNTIME_FIND_DEPENDENCIES "")
foreach(arguments IN LISTS runtime_dependencies)
  string(APPEND NAV_RUNTIME_FIND_DEPENDENCIES "find_dependency(${arguments})\n")
endforeach()
set(NAV_BAKE_FIND_ARGUMENTS "")
if(TARGET nav_bake)
  nav_package_find_arguments(bake_dependencies nav_bake)
  foreach(arguments IN LISTS bake_dependencies)
    if(NOT arguments IN_LIST runtime_dependencies)
      string(APPEND NAV_BAKE_FIND_ARGUMENTS " \"${arguments}\"")
    endif()
  endforeach()
endif()
configure_package_config_file(cmake/navbakeConfig.cmake.in
  ${PROJECT_BINARY_DIR}/navbakeConfig.cmake
  INSTALL_DESTINATION ${NAV_CMAKE_PACKAGE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/navbakeConfigVersion.cmake
  VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion)
install(FILES ${PROJECT_BINARY_DIR}/navbakeConfig.cmake
              ${PROJECT_BINARY_DIR}/navbakeConfigVersion.cmake
        DESTINATION ${NAV_CMAKE_PACKAGE_DIR} COMPONENT runtime)
