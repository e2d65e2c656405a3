# install(EXPORT) with components: find_package(navbake COMPONENTS runtime) pulls in no bake
# dependency (STYLE.md rule 11).
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(TARGETS nav_format nav_runtime EXPORT navbakeRuntimeTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY format/include/ runtime/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(EXPORT navbakeRuntimeTargets NAMESPACE nav:: FILE navbakeRuntimeTargets.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/navbake COMPONENT runtime)
if(TARGET nav_bake)
  install(TARGETS nav_bake EXPORT navbakeBakeTargets
          ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
  install(DIRECTORY bake/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
  install(EXPORT navbakeBakeTargets NAMESPACE nav:: FILE navbakeBakeTargets.cmake
          DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/navbake COMPONENT bake)
endif()
configure_package_config_file(cmake/navbakeConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/navbakeConfig.cmake
  INSTALL_DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/navbake)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/navbakeConfig.cmake
        DESTINATION ${CMAKE_INSTALL_LIBDIR}/cmake/navbake)
