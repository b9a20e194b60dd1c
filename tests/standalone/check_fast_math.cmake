# ctest case policy.fast_math_warning, run as
#   cmake -DCXX=<compiler> -DINCLUDE_DIR=<xform/include> -DSTD=<c++17> -DWORK_DIR=<dir> -P check_fast_math.cmake
# <xform/xform.hpp> compiled with -ffast-math must make the compiler print xform's warning
# (NaN and infinity guarantees do not hold), and must stay silent without -ffast-math and with
# -ffast-math -DXFORM_ALLOW_FAST_MATH.
cmake_minimum_required(VERSION 3.16)
foreach(var CXX INCLUDE_DIR STD WORK_DIR)
    if(NOT DEFINED ${var})
        message(FATAL_ERROR "check_fast_math.cmake: -D${var}=... is required")
    endif()
endforeach()

file(MAKE_DIRECTORY "${WORK_DIR}")
set(tu "${WORK_DIR}/fast_math_probe.cpp")
file(WRITE "${tu}" "#include <xform/xform.hpp>\nint main() { return 0; }\n")
set(warning_text "xform: compiled with -ffast-math")

function(compile expect_warning)
    set(cmd "${CXX}" "-std=${STD}" "-I${INCLUDE_DIR}" -fsyntax-only ${ARGN} "${tu}")
    string(REPLACE ";" " " shown "${cmd}")
    message(STATUS "${shown}")
    execute_process(COMMAND ${cmd} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE out)
    message("${out}")
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "the probe did not compile (${rc}); the warning must not be an error without -Werror")
    endif()
    string(FIND "${out}" "${warning_text}" at)
    if(expect_warning AND at EQUAL -1)
        message(FATAL_ERROR "no '${warning_text}' warning with: ${ARGN}")
    elseif(NOT expect_warning AND NOT at EQUAL -1)
        message(FATAL_ERROR "unexpected '${warning_text}' warning with: ${ARGN}")
    endif()
endfunction()

compile(TRUE -ffast-math)
compile(FALSE)
compile(FALSE -ffast-math -DXFORM_ALLOW_FAST_MATH)
message(STATUS "fast-math warning policy: OK")
