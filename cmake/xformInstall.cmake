# Install rules: headers, the exported target and a find_package(xform CONFIG) package.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

install(DIRECTORY include/xform DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS xform EXPORT xformTargets)
install(EXPORT xformTargets NAMESPACE xform:: DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/xform)

configure_package_config_file(${CMAKE_CURRENT_LIST_DIR}/xformConfig.cmake.in
    ${CMAKE_CURRENT_BINARY_DIR}/xformConfig.cmake
    INSTALL_DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/xform)
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/xformConfigVersion.cmake
    VERSION ${PROJECT_VERSION} COMPATIBILITY SameMajorVersion ARCH_INDEPENDENT)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/xformConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/xformConfigVersion.cmake
    DESTINATION ${CMAKE_INSTALL_DATADIR}/cmake/xform)
