cmake_minimum_required(VERSION 3.16)
project(xform VERSION 0.1.0 DESCRIPTION "Header-only C++17 3D transforms and rotations" LANGUAGES CXX)

if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
    set(XFORM_IS_TOP_LEVEL ON)
else()
    set(XFORM_IS_TOP_LEVEL OFF)
endif()

option(XFORM_BUILD_TESTS "Build the xform conformance test suite" ${XFORM_IS_TOP_LEVEL})
option(XFORM_BUILD_BENCHMARKS "Build the xform benchmarks (needs Google Benchmark and GLM)" ${XFORM_IS_TOP_LEVEL})
option(XFORM_BUILD_EXAMPLES "Build the xform examples" ${XFORM_IS_TOP_LEVEL})
option(XFORM_INSTALL "Generate the install target" ${XFORM_IS_TOP_LEVEL})

add_library(xform INTERFACE)
add_library(xform::xform ALIAS xform)
target_include_directories(xform INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:include>)
target_compile_features(xform INTERFACE cxx_std_17)

if(XFORM_INSTALL)
    include(cmake/xformInstall.cmake)
endif()

if(XFORM_BUILD_TESTS OR XFORM_BUILD_BENCHMARKS OR XFORM_BUILD_EXAMPLES)
    include(cmake/xformWarnings.cmake)
endif()

if(XFORM_BUILD_TESTS)
    enable_testing()
    add_subdirectory(tests)
endif()
if(XFORM_BUILD_BENCHMARKS)
    add_subdirectory(bench)
endif()
if(XFORM_BUILD_EXAMPLES)
    if(NOT XFORM_BUILD_TESTS)
        enable_testing()
    endif()
    add_subdirectory(examples)
endif()
