# A consumer that pulls xform in with FetchContent from a local source tree (no network):
#   cmake -S . -B build -DXFORM_FETCH_SOURCE_DIR=<xform source tree>
# FetchContent_MakeAvailable adds xform with add_subdirectory, so the same holds as for
# subdir_consumer/: xform defines xform::xform and builds and installs nothing unless asked.
cmake_minimum_required(VERSION 3.16)
project(xform_fetchcontent_consumer LANGUAGES CXX)

if(NOT XFORM_FETCH_SOURCE_DIR)
    message(FATAL_ERROR "-DXFORM_FETCH_SOURCE_DIR=<xform source tree> is required")
endif()

include(FetchContent)
FetchContent_Declare(xform SOURCE_DIR "${XFORM_FETCH_SOURCE_DIR}")
FetchContent_MakeAvailable(xform)

if(NOT TARGET xform::xform)
    message(FATAL_ERROR "FetchContent_MakeAvailable(xform) does not define xform::xform")
endif()
get_filename_component(expected "${XFORM_FETCH_SOURCE_DIR}" REALPATH)
get_filename_component(found "${xform_SOURCE_DIR}" REALPATH)
if(NOT found STREQUAL expected)
    message(FATAL_ERROR "xform_SOURCE_DIR is ${found}, expected ${expected}")
endif()
foreach(t xform_test_support xform_warnings)
    if(TARGET ${t})
        message(FATAL_ERROR "xform through FetchContent created its own target ${t} without being asked")
    endif()
endforeach()
if(XFORM_INSTALL)
    message(FATAL_ERROR "xform through FetchContent enabled its install rules without being asked")
endif()

add_executable(xform_consumer ../consumer/main.cpp)
target_link_libraries(xform_consumer PRIVATE xform::xform)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(xform_consumer PRIVATE -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror)
endif()

enable_testing()
add_test(NAME xform_consumer COMMAND xform_consumer)
