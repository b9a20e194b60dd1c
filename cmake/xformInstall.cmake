# Install rules: the headers, the exported target xform::xform, and a relocatable
# find_package(xform CONFIG) package with an architecture-independent version file (xform is
# header-only, so a 32-bit consumer may use a package installed from a 64-bit build).
#
#   cmake -S . -B build && cmake --install build --prefix /opt/xform
#   find_package(xform 0.1 CONFIG REQUIRED)  # with CMAKE_PREFIX_PATH=/opt/xform
#   target_link_libraries(app PRIVATE xform::xform)
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(XFORM_INSTALL_CMAKEDIR "${CMAKE_INSTALL_DATADIR}/cmake/xform"
    CACHE STRING "Where the xform CMake package files are installed, relative to the prefix")
mark_as_advanced(XFORM_INSTALL_CMAKEDIR)

install(DIRECTORY "${PROJECT_SOURCE_DIR}/include/xform"
    DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}"
    FILES_MATCHING PATTERN "*.hpp")
install(TARGETS xform EXPORT xformTargets)
install(EXPORT xformTargets
    NAMESPACE xform::
    FILE xformTargets.cmake
    DESTINATION "${XFORM_INSTALL_CMAKEDIR}")

configure_package_config_file("${CMAKE_CURRENT_LIST_DIR}/xformConfig.cmake.in"
    "${PROJECT_BINARY_DIR}/xformConfig.cmake"
    INSTALL_DESTINATION "${XFORM_INSTALL_CMAKEDIR}")
write_basic_package_version_file("${PROJECT_BINARY_DIR}/xformConfigVersion.cmake"
    VERSION ${PROJECT_VERSION}
    COMPATIBILITY SameMajorVersion
    ARCH_INDEPENDENT)
install(FILES
    "${PROJECT_BINARY_DIR}/xformConfig.cmake"
    "${PROJECT_BINARY_DIR}/xformConfigVersion.cmake"
    DESTINATION "${XFORM_INSTALL_CMAKEDIR}")
