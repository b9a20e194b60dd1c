# ctest case format.libcxx, run as
#   cmake -DCXX=<clang++-16> -DINCLUDE_DIR=<xform/include> -DSOURCE=<format_libcxx.cpp>
#         -DWORK_DIR=<dir> [-DWARNINGS="<flags>"] -P check_format.cmake
# <xform/format.hpp> where <format> exists: compiles tests/standalone/format_libcxx.cpp with
# clang++-16 -stdlib=libc++ -fexperimental-library -std=c++20 and the warnings as errors, and
# runs it (it asserts exact strings and equality with operator<<). libc++ 16 keeps <format>
# behind -fexperimental-library. Prints XFORM_SKIP (ctest: skipped) when there is no clang++-16,
# or when it cannot build a std::format program against libc++ (libc++-16-dev missing).
cmake_minimum_required(VERSION 3.16)
foreach(var CXX INCLUDE_DIR SOURCE WORK_DIR)
    if(NOT DEFINED ${var})
        message(FATAL_ERROR "check_format.cmake: -D${var}=... is required")
    endif()
endforeach()

if(NOT CXX OR NOT EXISTS "${CXX}")
    message("XFORM_SKIP: no clang++-16 found at configure time (scripts/install-deps.sh installs clang-16)")
    return()
endif()

set(flags -stdlib=libc++ -fexperimental-library -std=c++20)
separate_arguments(warnings UNIX_COMMAND "${WARNINGS}")
if(NOT warnings)
    set(warnings -Wall -Wextra -Werror)
endif()
file(MAKE_DIRECTORY "${WORK_DIR}")

# The probe: can this compiler and standard library build and link a std::format program?
set(probe "${WORK_DIR}/format_probe.cpp")
file(WRITE "${probe}" "#include <format>\nint main() { return std::format(\"{:.1f}\", 0.5).size() == 3 ? 0 : 1; }\n")
execute_process(COMMAND "${CXX}" ${flags} "${probe}" -o "${WORK_DIR}/format_probe"
    RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
    message("${out}")
    message("XFORM_SKIP: ${CXX} ${flags} cannot build a std::format program (libc++-16-dev and libc++abi-16-dev installed?)")
    return()
endif()

set(exe "${WORK_DIR}/format_libcxx")
set(cmd "${CXX}" ${flags} ${warnings} "-I${INCLUDE_DIR}" "${SOURCE}" -o "${exe}")
string(REPLACE ";" " " shown "${cmd}")
message(STATUS "${shown}")
execute_process(COMMAND ${cmd} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
if(NOT rc EQUAL 0)
    message("${out}")
    message(FATAL_ERROR "format_libcxx.cpp did not compile (${rc})")
endif()

execute_process(COMMAND "${exe}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
message("${out}")
if(NOT rc EQUAL 0)
    message(FATAL_ERROR "format_libcxx failed (${rc})")
endif()
message(STATUS "std::format of xform types with libc++: OK")
