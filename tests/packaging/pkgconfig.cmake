# ctest case packaging.pkgconfig: install xform into a prefix inside the build tree (as
# packaging.install does), then use it through the installed xform.pc with PKG_CONFIG_PATH
# pointing at <prefix>/share/pkgconfig: check what pkg-config reports, compile and run
# tests/packaging/consumer/main.cpp with the compiler and `pkg-config --cflags xform` (GCC and
# Clang), and configure, build and run tests/packaging/pkgconfig_consumer
# (pkg_check_modules(IMPORTED_TARGET)); then move the prefix and do it again (xform.pc is
# ${pcfiledir}-relative). Prints XFORM_SKIP (ctest: skipped) when there is no pkg-config.
include("${CMAKE_CURRENT_LIST_DIR}/common.cmake")

find_program(XFORM_PKG_CONFIG NAMES pkg-config pkgconf)
if(NOT XFORM_PKG_CONFIG)
    message("XFORM_SKIP: no pkg-config or pkgconf on the PATH (scripts/install-deps.sh installs pkgconf)")
    return()
endif()

set(prefix "${WORK_DIR}/prefix")
xform_install_into("${prefix}" "${WORK_DIR}/xform-build")

# header-only and architecture-independent: under the datadir, not the libdir.
set(pc_rel "share/pkgconfig")
if(NOT EXISTS "${prefix}/${pc_rel}/xform.pc")
    file(GLOB_RECURSE found "${prefix}/*.pc")
    message(FATAL_ERROR "xform.pc was not installed into ${prefix}/${pc_rel} (.pc files found: ${found})")
endif()

# No sysroot rewriting of the paths xform.pc gives.
unset(ENV{PKG_CONFIG_SYSROOT_DIR})

# pkg_config(<out> <args>...): the output of pkg-config <args>, stripped.
function(pkg_config out)
    string(REPLACE ";" " " shown "${ARGN}")
    xform_step("pkg-config ${shown}" COMMAND "${XFORM_PKG_CONFIG}" ${ARGN})
    string(STRIP "${XFORM_STEP_OUTPUT}" stripped)
    set(${out} "${stripped}" PARENT_SCOPE)
endfunction()

set(main "${XFORM_SOURCE_DIR}/tests/packaging/consumer/main.cpp")
set(std "${XFORM_CXX_STANDARD}")
if(NOT std)
    set(std 17)
endif()
separate_arguments(outer_flags UNIX_COMMAND "${XFORM_CXX_FLAGS} ${XFORM_CXX_FLAGS_CONFIG}")
separate_arguments(outer_ldflags UNIX_COMMAND "${XFORM_EXE_LINKER_FLAGS}")

function(check_prefix prefix_dir tag)
    set(ENV{PKG_CONFIG_PATH} "${prefix_dir}/${pc_rel}")
    message(STATUS "[xform packaging] PKG_CONFIG_PATH=$ENV{PKG_CONFIG_PATH}")
    get_filename_component(expected_inc "${prefix_dir}/include" REALPATH)

    # What pkg-config reports: the project's version, -I<prefix>/include and no libraries.
    pkg_config(version --modversion xform)
    if(NOT version STREQUAL XFORM_VERSION)
        message(FATAL_ERROR "pkg-config --modversion xform gives '${version}', expected ${XFORM_VERSION}")
    endif()
    xform_step("pkg-config --exists xform >= ${XFORM_VERSION}" COMMAND "${XFORM_PKG_CONFIG}"
        --exists "xform >= ${XFORM_VERSION}")
    pkg_config(libs --libs xform)
    if(NOT libs STREQUAL "")
        message(FATAL_ERROR "pkg-config --libs xform gives '${libs}'; xform is header-only")
    endif()
    pkg_config(cflags_str --cflags xform)
    separate_arguments(cflags UNIX_COMMAND "${cflags_str}")
    set(incs)
    foreach(flag IN LISTS cflags)
        if(flag MATCHES "^-I(.+)$")
            get_filename_component(dir "${CMAKE_MATCH_1}" REALPATH)
            list(APPEND incs "${dir}")
        else()
            message(FATAL_ERROR "pkg-config --cflags xform gives an unexpected flag '${flag}' in '${cflags_str}'")
        endif()
    endforeach()
    if(NOT incs STREQUAL expected_inc)
        message(FATAL_ERROR "pkg-config --cflags xform gives '${cflags_str}', expected -I${expected_inc}")
    endif()

    # c++ $(pkg-config --cflags xform) main.cpp, with the outer build's compiler and flags.
    if(XFORM_CXX_COMPILER_ID MATCHES "GNU|Clang")
        set(exe "${WORK_DIR}/direct-${tag}/xform_consumer")
        file(MAKE_DIRECTORY "${WORK_DIR}/direct-${tag}")
        xform_step("compile with pkg-config --cflags" COMMAND "${XFORM_CXX_COMPILER}" ${outer_flags}
            "-std=c++${std}" -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror ${cflags}
            "${main}" ${outer_ldflags} -o "${exe}")
        xform_step("run" COMMAND "${exe}")
    endif()

    # The CMake route: pkg_check_modules(xform REQUIRED IMPORTED_TARGET xform).
    set(build "${WORK_DIR}/consumer-build-${tag}")
    xform_step("configure pkg-config consumer" COMMAND "${CMAKE_COMMAND}"
        -S "${XFORM_SOURCE_DIR}/tests/packaging/pkgconfig_consumer" -B "${build}" ${XFORM_NESTED_ARGS}
        "-DPKG_CONFIG_EXECUTABLE=${XFORM_PKG_CONFIG}" "-DXFORM_EXPECTED_PREFIX=${prefix_dir}")
    xform_step("build pkg-config consumer" COMMAND "${CMAKE_COMMAND}" --build "${build}" --config "${CONFIG}")
    xform_step("run pkg-config consumer" COMMAND "${XFORM_CTEST_COMMAND}" --output-on-failure -C "${CONFIG}"
        WORKING_DIRECTORY "${build}")
endfunction()

check_prefix("${prefix}" installed)

# Relocated: the same install, moved to another prefix, still works.
file(RENAME "${prefix}" "${WORK_DIR}/moved-prefix")
check_prefix("${WORK_DIR}/moved-prefix" moved)
message(STATUS "[xform packaging] pkg-config consumer: OK")
