# Helpers for the packaging ctest cases, run as `cmake -DSETTINGS=... -DWORK_DIR=... -P <case>.cmake`.
# SETTINGS is the file generated from settings.cmake.in; CONFIG the configuration under test
# (multi-config generators); WORK_DIR a scratch directory inside the outer build tree.
cmake_minimum_required(VERSION 3.16)

foreach(var SETTINGS WORK_DIR)
    if(NOT DEFINED ${var})
        message(FATAL_ERROR "${CMAKE_CURRENT_LIST_FILE}: -D${var}=... is required")
    endif()
endforeach()
include("${SETTINGS}")
if(NOT CONFIG)
    set(CONFIG "${XFORM_BUILD_TYPE}")
endif()
if(NOT CONFIG)
    set(CONFIG Release)
endif()

# Arguments that give a nested configure the outer build's generator, compiler and flags.
set(XFORM_NESTED_ARGS -G "${XFORM_GENERATOR}" "-DCMAKE_CXX_COMPILER=${XFORM_CXX_COMPILER}"
    "-DCMAKE_CXX_FLAGS=${XFORM_CXX_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${XFORM_EXE_LINKER_FLAGS}"
    -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF -DCMAKE_FIND_PACKAGE_NO_PACKAGE_REGISTRY=ON)
if(XFORM_GENERATOR_PLATFORM)
    list(APPEND XFORM_NESTED_ARGS -A "${XFORM_GENERATOR_PLATFORM}")
endif()
if(XFORM_GENERATOR_TOOLSET)
    list(APPEND XFORM_NESTED_ARGS -T "${XFORM_GENERATOR_TOOLSET}")
endif()
if(XFORM_MAKE_PROGRAM)
    list(APPEND XFORM_NESTED_ARGS "-DCMAKE_MAKE_PROGRAM=${XFORM_MAKE_PROGRAM}")
endif()
if(XFORM_CXX_COMPILER_LAUNCHER)
    list(APPEND XFORM_NESTED_ARGS "-DCMAKE_CXX_COMPILER_LAUNCHER=${XFORM_CXX_COMPILER_LAUNCHER}")
endif()
if(XFORM_BUILD_TYPE)
    string(TOUPPER "${XFORM_BUILD_TYPE}" cfg_upper)
    list(APPEND XFORM_NESTED_ARGS "-DCMAKE_BUILD_TYPE=${XFORM_BUILD_TYPE}"
        "-DCMAKE_CXX_FLAGS_${cfg_upper}=${XFORM_CXX_FLAGS_CONFIG}")
endif()
if(XFORM_CXX_STANDARD)
    list(APPEND XFORM_NESTED_ARGS "-DCMAKE_CXX_STANDARD=${XFORM_CXX_STANDARD}")
endif()
if(NOT XFORM_CXX_EXTENSIONS STREQUAL "")
    list(APPEND XFORM_NESTED_ARGS "-DCMAKE_CXX_EXTENSIONS=${XFORM_CXX_EXTENSIONS}")
endif()

# xform_step(<description> COMMAND <args>...): runs one step, echoing it; fails the case if it fails.
function(xform_step what)
    cmake_parse_arguments(PARSE_ARGV 1 arg "" "WORKING_DIRECTORY" "COMMAND")
    if(NOT arg_WORKING_DIRECTORY)
        set(arg_WORKING_DIRECTORY "${WORK_DIR}")
    endif()
    string(REPLACE ";" " " shown "${arg_COMMAND}")
    message(STATUS "[xform packaging] ${what}: ${shown}")
    execute_process(COMMAND ${arg_COMMAND} WORKING_DIRECTORY "${arg_WORKING_DIRECTORY}"
        RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
    message("${out}")
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "[xform packaging] FAILED (${rc}): ${what}")
    endif()
    set(XFORM_STEP_OUTPUT "${out}" PARENT_SCOPE)
endfunction()

# xform_install_into(<prefix> <build dir>): a build of xform alone (no tests, benchmarks or
# examples) with the outer build's toolchain, installed into <prefix>.
function(xform_install_into prefix build_dir)
    xform_step("configure xform" COMMAND "${CMAKE_COMMAND}" -S "${XFORM_SOURCE_DIR}" -B "${build_dir}"
        ${XFORM_NESTED_ARGS} -DXFORM_BUILD_TESTS=OFF -DXFORM_BUILD_BENCHMARKS=OFF -DXFORM_BUILD_EXAMPLES=OFF
        -DXFORM_INSTALL=ON "-DCMAKE_INSTALL_PREFIX=${prefix}")
    xform_step("build xform" COMMAND "${CMAKE_COMMAND}" --build "${build_dir}" --config "${CONFIG}")
    xform_step("install xform" COMMAND "${CMAKE_COMMAND}" --install "${build_dir}" --config "${CONFIG}")
endfunction()

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
