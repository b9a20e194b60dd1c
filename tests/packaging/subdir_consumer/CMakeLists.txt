# A consumer that vendors xform and uses it through add_subdirectory:
#   cmake -S . -B build -DXFORM_SOURCE_DIR=<xform source tree> [-DXFORM_BUILD_TESTS=ON]
# With XFORM_BUILD_TESTS=ON, xform's conformance suite is built with this project's compiler and
# flags, and `ctest -L conformance` in this project's build directory runs it. That needs the
# enable_testing() below, at this project's top level.
cmake_minimum_required(VERSION 3.16)
project(xform_subdir_consumer LANGUAGES CXX)

set(XFORM_SOURCE_DIR "${CMAKE_CURRENT_LIST_DIR}/../../.." CACHE PATH "The xform source tree")
option(XFORM_BUILD_TESTS "Build xform's conformance suite" OFF)

enable_testing()
add_subdirectory("${XFORM_SOURCE_DIR}" xform)

if(NOT TARGET xform::xform)
    message(FATAL_ERROR "add_subdirectory(xform) does not define xform::xform")
endif()

# As a subdirectory, xform builds nothing of its own unless asked, and installs nothing.
if(XFORM_BUILD_TESTS)
    if(NOT TARGET xform_test_support)
        message(FATAL_ERROR "XFORM_BUILD_TESTS=ON but xform's test suite was not added")
    endif()
else()
    foreach(t xform_test_support xform_warnings)
        if(TARGET ${t})
            message(FATAL_ERROR "xform as a subdirectory created its own target ${t} without being asked")
        endif()
    endforeach()
endif()
if(XFORM_INSTALL)
    message(FATAL_ERROR "xform as a subdirectory enabled its install rules without being asked")
endif()

add_executable(xform_consumer ../consumer/main.cpp)
target_link_libraries(xform_consumer PRIVATE xform::xform)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(xform_consumer PRIVATE -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror)
endif()

add_test(NAME xform_consumer COMMAND xform_consumer)
