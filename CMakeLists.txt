cmake_minimum_required(VERSION 3.16...3.28)
project(xform VERSION 0.1.0 DESCRIPTION "Header-only C++17 3D transforms and rotations" LANGUAGES CXX)

# xform is "top level" when it is the project being configured, not a subdirectory of a
# consumer's project (PROJECT_IS_TOP_LEVEL needs CMake 3.21).
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
    set(XFORM_IS_TOP_LEVEL ON)
else()
    set(XFORM_IS_TOP_LEVEL OFF)
endif()

# Tests, benchmarks and examples are built only when xform is the top-level project, or when a
# consumer asks for them. A consumer that uses add_subdirectory(xform) and wants to run the
# conformance suite with its own compiler and flags sets XFORM_BUILD_TESTS=ON and calls
# enable_testing() in its own top-level CMakeLists.txt before add_subdirectory (see README).
option(XFORM_BUILD_TESTS "Build the xform conformance test suite (needs GoogleTest and GLM)" ${XFORM_IS_TOP_LEVEL})
option(XFORM_BUILD_BENCHMARKS "Build the xform benchmarks (needs Google Benchmark and GLM)" ${XFORM_IS_TOP_LEVEL})
option(XFORM_BUILD_EXAMPLES "Build the xform examples" ${XFORM_IS_TOP_LEVEL})
option(XFORM_INSTALL "Generate the install target, the find_package(xform CONFIG) package and xform.pc" ${XFORM_IS_TOP_LEVEL})
option(XFORM_TEST_PACKAGING
    "With XFORM_BUILD_TESTS: add the ctest cases (label packaging) that install xform and build consumer projects"
    ${XFORM_IS_TOP_LEVEL})
option(XFORM_BUILD_FUZZERS "Build the libFuzzer harnesses (Clang only)" OFF)
option(XFORM_BUILD_SWEEPS "With XFORM_BUILD_TESTS: build the long sweeps (ctest label sweep) and the docs/accuracy.md generator" ON)

include(GNUInstallDirs)

add_library(xform INTERFACE)
add_library(xform::xform ALIAS xform)
target_include_directories(xform INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(xform INTERFACE cxx_std_17)

if(XFORM_INSTALL)
    include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/xformInstall.cmake)
endif()

if(XFORM_BUILD_TESTS OR XFORM_BUILD_BENCHMARKS OR XFORM_BUILD_EXAMPLES)
    include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/xformWarnings.cmake)
endif()

if(XFORM_BUILD_TESTS OR XFORM_BUILD_EXAMPLES)
    # Registers tests in this directory and below. When xform is a subdirectory, ctest sees them
    # from the consumer's build root only if the consumer's top level calls enable_testing() too.
    enable_testing()
endif()

if(XFORM_BUILD_TESTS)
    add_subdirectory(tests)
endif()
if(XFORM_BUILD_BENCHMARKS)
    add_subdirectory(bench)
endif()
if(XFORM_BUILD_EXAMPLES)
    add_subdirectory(examples)
endif()
if(XFORM_BUILD_FUZZERS)
    add_subdirectory(fuzz)
endif()

# The API reference: a docs target when Doxygen is found (cmake/xformDocs.cmake).
include(${CMAKE_CURRENT_SOURCE_DIR}/cmake/xformDocs.cmake)
