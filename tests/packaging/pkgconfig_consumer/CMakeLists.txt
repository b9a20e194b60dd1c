# A consumer of an installed xform through its pkg-config file, xform.pc:
#   PKG_CONFIG_PATH=<xform install prefix>/share/pkgconfig cmake -S . -B build
cmake_minimum_required(VERSION 3.16)
project(xform_pkgconfig_consumer LANGUAGES CXX)

find_package(PkgConfig REQUIRED)
pkg_check_modules(xform REQUIRED IMPORTED_TARGET xform>=0.1)
message(STATUS "xform ${xform_VERSION} from pkg-config, include directories: ${xform_INCLUDE_DIRS}")

if(NOT TARGET PkgConfig::xform)
    message(FATAL_ERROR "pkg_check_modules(IMPORTED_TARGET) did not define PkgConfig::xform")
endif()
if(xform_LIBRARIES)
    message(FATAL_ERROR "xform.pc names libraries to link (${xform_LIBRARIES}); xform is header-only")
endif()

# The headers must come from the prefix under test, not the source tree.
if(DEFINED XFORM_EXPECTED_PREFIX)
    get_filename_component(expected "${XFORM_EXPECTED_PREFIX}" REALPATH)
    if(NOT xform_INCLUDE_DIRS)
        message(FATAL_ERROR "xform.pc gives no include directory")
    endif()
    foreach(dir IN LISTS xform_INCLUDE_DIRS)
        get_filename_component(dir "${dir}" REALPATH)
        string(FIND "${dir}" "${expected}/" at)
        if(NOT at EQUAL 0)
            message(FATAL_ERROR "xform.pc include directory ${dir} is outside ${expected}")
        endif()
    endforeach()
endif()

add_executable(xform_consumer ../consumer/main.cpp)
target_link_libraries(xform_consumer PRIVATE PkgConfig::xform)
# xform.pc carries no -std flag; C++17 is the consumer's to ask for.
target_compile_features(xform_consumer PRIVATE cxx_std_17)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(xform_consumer PRIVATE -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Werror)
endif()

enable_testing()
add_test(NAME xform_consumer COMMAND xform_consumer)
