# ctest case cuda.device_compile: xform as CUDA device code, with every compiler the machine has.
#
#   clang++-16 -x cuda --cuda-device-only -nocudainc -nocudalib: every public header in a TU of its
#     own, and tests/cuda/kernel.cu in C++17 and C++20, emitted as PTX (-S; no ptxas, no CUDA
#     install needed). Without the CUDA headers, tests/cuda/clang_nocudainc_shim.h (pre-included)
#     declares what clang's CUDA runtime wrapper would: __host__/__device__/__global__, device
#     malloc/free, and the device math functions.
#   nvcc (where found): the umbrella header <xform/xform.hpp> and the kernel, to PTX, with
#     -Werror all-warnings and the host compiler's -Wall -Wextra -Werror.
#
# Inputs (-D): SOURCE_DIR, WORK_DIR, CLANG (may be empty), NVCC (may be empty), HOST_CXX.
# The case fails if neither compiler exists (SKIP_REGULAR_EXPRESSION makes "XFORM_SKIP:" a skip).
cmake_minimum_required(VERSION 3.16)

file(REMOVE_RECURSE "${WORK_DIR}")
file(MAKE_DIRECTORY "${WORK_DIR}")
set(include_dir "${SOURCE_DIR}/include")
set(kernel "${SOURCE_DIR}/tests/cuda/kernel.cu")
file(GLOB headers "${include_dir}/xform/*.hpp")
list(SORT headers)
list(REMOVE_ITEM headers "${include_dir}/xform/glm.hpp")  # needs GLM, a host library

set(compiled 0)
function(xform_cuda_run what)
    execute_process(COMMAND ${ARGN} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
        message(FATAL_ERROR "xform-cuda: ${what} failed (exit ${rc}):\n${ARGN}\n${out}\n${err}")
    endif()
    if(NOT "${out}${err}" STREQUAL "")
        message(FATAL_ERROR "xform-cuda: ${what} printed diagnostics:\n${out}\n${err}")
    endif()
endfunction()

if(CLANG)
    set(clang_flags -x cuda --cuda-device-only -nocudainc -nocudalib --cuda-gpu-arch=sm_70
        -Wno-unknown-cuda-version -include "${SOURCE_DIR}/tests/cuda/clang_nocudainc_shim.h"
        "-I${include_dir}" -Wall -Wextra -Wpedantic -Werror -O2 -S)
    foreach(header IN LISTS headers)
        get_filename_component(name "${header}" NAME_WE)
        set(tu "${WORK_DIR}/header_${name}.cu")
        file(WRITE "${tu}" "#include <xform/${name}.hpp>\n__global__ void xform_touch() {}\n")
        xform_cuda_run("clang device compile of <xform/${name}.hpp>"
            "${CLANG}" ${clang_flags} -std=c++17 "${tu}" -o "${WORK_DIR}/header_${name}.ptx")
    endforeach()
    foreach(std 17 20)
        xform_cuda_run("clang device compile of kernel.cu (C++${std})"
            "${CLANG}" ${clang_flags} -std=c++${std} "${kernel}" -o "${WORK_DIR}/kernel_clang_${std}.ptx")
        file(STRINGS "${WORK_DIR}/kernel_clang_${std}.ptx" entries REGEX "^\\.visible \\.entry")
        list(LENGTH entries n)
        if(NOT n EQUAL 2)
            message(FATAL_ERROR "xform-cuda: kernel_clang_${std}.ptx has ${n} kernel entries, expected 2")
        endif()
    endforeach()
    list(LENGTH headers nh)
    message(STATUS "xform-cuda: clang: ${nh} headers and the kernel (C++17, C++20) compile as device code")
    set(compiled 1)
endif()

if(NVCC)
    set(nvcc_flags -std=c++17 -arch=sm_80 -ptx "-I${include_dir}" -Werror all-warnings
        -Xcompiler -Wall,-Wextra,-Werror)
    if(HOST_CXX)
        list(APPEND nvcc_flags -ccbin "${HOST_CXX}")
    endif()
    set(tu "${WORK_DIR}/umbrella.cu")
    file(WRITE "${tu}" "#include <xform/xform.hpp>\n__global__ void xform_touch() {}\n")
    xform_cuda_run("nvcc device compile of <xform/xform.hpp>"
        "${NVCC}" ${nvcc_flags} "${tu}" -o "${WORK_DIR}/umbrella_nvcc.ptx")
    xform_cuda_run("nvcc device compile of kernel.cu"
        "${NVCC}" ${nvcc_flags} "${kernel}" -o "${WORK_DIR}/kernel_nvcc.ptx")
    file(STRINGS "${WORK_DIR}/kernel_nvcc.ptx" entries REGEX "^\\.visible \\.entry")
    list(LENGTH entries n)
    if(NOT n EQUAL 2)
        message(FATAL_ERROR "xform-cuda: kernel_nvcc.ptx has ${n} kernel entries, expected 2")
    endif()
    message(STATUS "xform-cuda: nvcc: <xform/xform.hpp> and the kernel compile as device code")
    set(compiled 1)
endif()

if(NOT compiled)
    message("XFORM_SKIP: neither clang++-16 nor nvcc found")
endif()
