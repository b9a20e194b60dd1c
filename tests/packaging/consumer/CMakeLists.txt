# A consumer of an installed xform package, the way a downstream project uses it:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<xform install prefix>
cmake_minimum_required(VERSION 3.16)
project(xform_consumer LANGUAGES CXX)

# A version from a future major release must be rejected (SameMajorVersion); the real request
# below must then still succeed.
find_package(xform 99 CONFIG QUIET)
if(xform_FOUND)
    message(FATAL_ERROR "find_package(xform 99) accepted version ${xform_VERSION}")
endif()
unset(xform_DIR CACHE)

find_package(xform 0.1 CONFIG REQUIRED)
message(STATUS "xform ${xform_VERSION} found in ${xform_DIR}")

if(NOT TARGET xform::xform)
    message(FATAL_ERROR "the xform package does not define xform::xform")
endif()

# The package must come from the prefix under test, with the prefix's headers, not the source tree.
if(DEFINED XFORM_EXPECTED_PREFIX)
    get_filename_component(expected "${XFORM_EXPECTED_PREFIX}" REALPATH)
    get_filename_component(found "${xform_DIR}" REALPATH)
    string(FIND "${found}" "${expected}/" at)
    if(NOT at EQUAL 0)
        message(FATAL_ERROR "xform found in ${found}, expected under ${expected}")
    endif()
    get_target_property(incs xform::xform INTERFACE_INCLUDE_DIRECTORIES)
    foreach(dir IN LISTS incs)
        get_filename_component(dir "${dir}" REALPATH)
        string(FIND "${dir}" "${expected}/" at)
        if(NOT at EQUAL 0)
            message(FATAL_ERROR "xform::xform include directory ${dir} is outside ${expected}")
        endif()
    endforeach()
endif()

add_executable(xform_consumer main.cpp)
target_link_libraries(xform_consumer PRIVATE xform::xform)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(xform_consumer PRIVATE -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror)
endif()

enable_testing()
add_test(NAME xform_consumer COMMAND xform_consumer)
