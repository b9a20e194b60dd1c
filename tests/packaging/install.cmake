# ctest case packaging.install: install xform into a prefix inside the build tree, check the
# installed package, then configure, build and run tests/packaging/consumer against it with
# find_package(xform CONFIG REQUIRED); then move the prefix and do it again (the package is
# relocatable).
include("${CMAKE_CURRENT_LIST_DIR}/common.cmake")

set(prefix "${WORK_DIR}/prefix")

# 1. A build of xform alone (no tests, benchmarks or examples), installed into the prefix.
xform_install_into("${prefix}" "${WORK_DIR}/xform-build")

# 2. What was installed: every public header, and the package files.
file(GLOB_RECURSE src_headers RELATIVE "${XFORM_SOURCE_DIR}/include/xform"
    "${XFORM_SOURCE_DIR}/include/xform/*.hpp" "${XFORM_SOURCE_DIR}/include/xform/*.h"
    "${XFORM_SOURCE_DIR}/include/xform/*.inl")
if(NOT src_headers)
    message(FATAL_ERROR "no headers found in ${XFORM_SOURCE_DIR}/include/xform")
endif()
foreach(h IN LISTS src_headers)
    if(NOT EXISTS "${prefix}/include/xform/${h}")
        message(FATAL_ERROR "header xform/${h} was not installed into ${prefix}/include")
    endif()
endforeach()
file(GLOB_RECURSE config_files "${prefix}/*/xformConfig.cmake")
list(LENGTH config_files n)
if(NOT n EQUAL 1)
    message(FATAL_ERROR "expected one installed xformConfig.cmake, found: ${config_files}")
endif()
get_filename_component(pkgdir "${config_files}" DIRECTORY)
foreach(f xformConfigVersion.cmake xformTargets.cmake)
    if(NOT EXISTS "${pkgdir}/${f}")
        message(FATAL_ERROR "${f} was not installed beside ${config_files}")
    endif()
endforeach()
# The version file as find_package evaluates it: any pointer size (ARCH_INDEPENDENT: xform is
# header-only), the same major version only (SameMajorVersion).
function(check_version_file requested sizeof_void_p expect_compatible)
    set(PACKAGE_FIND_NAME xform)
    set(PACKAGE_FIND_VERSION ${requested})
    string(REGEX MATCH "^[0-9]+" PACKAGE_FIND_VERSION_MAJOR "${requested}")
    set(PACKAGE_FIND_VERSION_COUNT 2)
    set(CMAKE_SIZEOF_VOID_P ${sizeof_void_p})
    include("${pkgdir}/xformConfigVersion.cmake")
    if(PACKAGE_VERSION_UNSUITABLE OR NOT PACKAGE_VERSION_COMPATIBLE STREQUAL expect_compatible)
        message(FATAL_ERROR "xformConfigVersion.cmake: request ${requested} with sizeof(void*) = "
            "${sizeof_void_p} gives compatible='${PACKAGE_VERSION_COMPATIBLE}' unsuitable="
            "'${PACKAGE_VERSION_UNSUITABLE}'; expected compatible=${expect_compatible}")
    endif()
endfunction()
check_version_file(0.1 8 TRUE)
check_version_file(0.1 4 TRUE)
check_version_file(0.0 4 TRUE)
check_version_file(99.0 8 FALSE)
list(LENGTH src_headers nh)
message(STATUS "[xform packaging] installed ${nh} headers and the package in ${pkgdir}")

# 3. The consumer, against the prefix.
function(build_and_run_consumer prefix_dir build_dir)
    xform_step("configure consumer" COMMAND "${CMAKE_COMMAND}" -S "${XFORM_SOURCE_DIR}/tests/packaging/consumer"
        -B "${build_dir}" ${XFORM_NESTED_ARGS} "-DCMAKE_PREFIX_PATH=${prefix_dir}"
        "-DXFORM_EXPECTED_PREFIX=${prefix_dir}")
    xform_step("build consumer" COMMAND "${CMAKE_COMMAND}" --build "${build_dir}" --config "${CONFIG}")
    xform_step("run consumer" COMMAND "${XFORM_CTEST_COMMAND}" --output-on-failure -C "${CONFIG}"
        WORKING_DIRECTORY "${build_dir}")
endfunction()
build_and_run_consumer("${prefix}" "${WORK_DIR}/consumer-build")

# 4. Relocated: the same package, moved to another prefix, still works.
file(RENAME "${prefix}" "${WORK_DIR}/moved-prefix")
build_and_run_consumer("${WORK_DIR}/moved-prefix" "${WORK_DIR}/consumer-build-moved")
message(STATUS "[xform packaging] find_package(xform CONFIG) consumer: OK")
