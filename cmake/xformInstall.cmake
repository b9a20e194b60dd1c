# Install rules: the headers, the exported target xform::xform, a relocatable
# find_package(xform CONFIG) package with an architecture-independent version file (xform is
# header-only, so a 32-bit consumer may use a package installed from a 64-bit build), and a
# relocatable pkg-config file xform.pc (below).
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

# pkg-config file xform.pc, for builds that do not use CMake:
#   PKG_CONFIG_PATH=/opt/xform/share/pkgconfig c++ -std=c++17 $(pkg-config --cflags xform) app.cpp
# xform is header-only and architecture-independent, so it goes under the datadir (share/), not
# the libdir. Its prefix is ${pcfiledir}-relative, so a moved install still works.
set(XFORM_INSTALL_PKGCONFIGDIR "${CMAKE_INSTALL_DATADIR}/pkgconfig"
    CACHE STRING "Where xform.pc is installed, relative to the prefix")
mark_as_advanced(XFORM_INSTALL_PKGCONFIGDIR)

if(IS_ABSOLUTE "${XFORM_INSTALL_PKGCONFIGDIR}")
    set(XFORM_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
else()
    # The path from the .pc file's directory back up to the prefix: "../.." for share/pkgconfig.
    file(RELATIVE_PATH xform_pc_up "/xform_prefix/${XFORM_INSTALL_PKGCONFIGDIR}" "/xform_prefix")
    string(REGEX REPLACE "/+$" "" xform_pc_up "${xform_pc_up}")
    set(XFORM_PC_PREFIX "\${pcfiledir}/${xform_pc_up}")
    unset(xform_pc_up)
endif()
if(IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
    set(XFORM_PC_INCLUDEDIR "${CMAKE_INSTALL_INCLUDEDIR}")
else()
    set(XFORM_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
endif()
configure_file("${CMAKE_CURRENT_LIST_DIR}/xform.pc.in" "${PROJECT_BINARY_DIR}/xform.pc" @ONLY)
install(FILES "${PROJECT_BINARY_DIR}/xform.pc" DESTINATION "${XFORM_INSTALL_PKGCONFIGDIR}")
