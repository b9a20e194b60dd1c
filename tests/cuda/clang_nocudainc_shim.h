// Pre-included (-include) by tests/cuda/check_cuda.cmake for clang++ -x cuda -nocudainc: what
// clang's CUDA runtime wrapper would declare from the CUDA headers, so that a device-only compile
// needs no CUDA install. The execution-space keywords as the attributes they stand for, the
// device malloc/free that clang's <new> wrapper calls, and clang's own device declarations of the
// <cmath> functions.
#ifndef XFORM_TEST_CLANG_NOCUDAINC_SHIM_H
#define XFORM_TEST_CLANG_NOCUDAINC_SHIM_H

#define __host__ __attribute__((host))
#define __device__ __attribute__((device))
#define __global__ __attribute__((global))
#define XFORM_CUDA_NO_HEADERS 1

extern "C" {
__device__ void* malloc(__SIZE_TYPE__ size);
__device__ void free(void* ptr);
}

#include <__clang_cuda_math_forward_declares.h>

#endif
