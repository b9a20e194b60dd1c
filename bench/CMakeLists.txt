# xform benchmarks: xform beside GLM on identical seeded inputs (Google Benchmark).
#
# Three binaries from the same sources, with the same compiler and flags; only the adapter in
# impl/ differs:
#   bench_xform      xform
#   bench_glm        GLM plain
#   bench_glm_simd   GLM with GLM_FORCE_INTRINSICS + GLM_FORCE_DEFAULT_ALIGNED_GENTYPES (a binary
#                    of its own: the switches change GLM's types, so mixing would break the ODR)
# Benchmark names are `<op>/<impl>`; scripts/bench_table.py pairs them. Ops GLM has no
# equivalent of are registered in bench_xform only (add_xform_only in bench_common.hpp).
# scripts/bench.sh is the README's bench command (build, demo, run, table).
find_package(benchmark REQUIRED)
find_package(glm REQUIRED CONFIG)

set(XFORM_BENCH_OPT_FLAGS "-O2 -march=native" CACHE STRING
    "Optimization and target flags of every benchmark binary (the same for all implementations)")
separate_arguments(_xform_bench_opts UNIX_COMMAND "${XFORM_BENCH_OPT_FLAGS}")

if(NOT CMAKE_BUILD_TYPE MATCHES "^(Release|RelWithDebInfo|MinSizeRel)$")
    message(STATUS "xform benchmarks: CMAKE_BUILD_TYPE is '${CMAKE_BUILD_TYPE}': build them as Release to "
                   "measure (without NDEBUG, xform's precondition checks are compiled in)")
endif()

# What the binaries print as their flags: the compile line's own flags, in order.
string(TOUPPER "${CMAKE_BUILD_TYPE}" _xform_bt)
set(XFORM_BENCH_FLAGS_STRING "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${_xform_bt}} ${XFORM_BENCH_OPT_FLAGS}")
string(REGEX REPLACE "  +" " " XFORM_BENCH_FLAGS_STRING "${XFORM_BENCH_FLAGS_STRING}")
string(STRIP "${XFORM_BENCH_FLAGS_STRING}" XFORM_BENCH_FLAGS_STRING)
set(XFORM_BENCH_COMPILER_STRING "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} (${CMAKE_CXX_COMPILER})")
configure_file(xform_bench_config.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/xform_bench_config.hpp @ONLY)

set(_xform_bench_sources bench_main.cpp bench_core.cpp)
set(_xform_bench_has_rotation 0)
if(EXISTS ${PROJECT_SOURCE_DIR}/include/xform/rotation.hpp)
    list(APPEND _xform_bench_sources bench_rotation.cpp)
    set(_xform_bench_has_rotation 1)
endif()

set(_xform_bench_has_transforms 0)
if(EXISTS ${PROJECT_SOURCE_DIR}/include/xform/inverse.hpp AND EXISTS ${PROJECT_SOURCE_DIR}/include/xform/affine.hpp)
    list(APPEND _xform_bench_sources bench_transforms.cpp)
    set(_xform_bench_has_transforms 1)
endif()
set(_xform_bench_has_euler 0)
if(EXISTS ${PROJECT_SOURCE_DIR}/include/xform/euler.hpp)
    list(APPEND _xform_bench_sources bench_euler.cpp)
    set(_xform_bench_has_euler 1)
endif()
set(_xform_bench_has_lie 0)
if(EXISTS ${PROJECT_SOURCE_DIR}/include/xform/so3.hpp AND EXISTS ${PROJECT_SOURCE_DIR}/include/xform/se3.hpp
   AND EXISTS ${PROJECT_SOURCE_DIR}/include/xform/quat_exp.hpp)
    list(APPEND _xform_bench_sources bench_lie.cpp)
    set(_xform_bench_has_lie 1)
endif()
set(_xform_bench_has_interpolate 0)
if(EXISTS ${PROJECT_SOURCE_DIR}/include/xform/interpolate.hpp AND EXISTS ${PROJECT_SOURCE_DIR}/include/xform/dual_quat.hpp)
    list(APPEND _xform_bench_sources bench_interpolate.cpp)
    set(_xform_bench_has_interpolate 1)
endif()
set(_xform_bench_has_hierarchy 0)
if(EXISTS ${PROJECT_SOURCE_DIR}/include/xform/hierarchy.hpp)
    list(APPEND _xform_bench_sources bench_hierarchy.cpp)
    set(_xform_bench_has_hierarchy 1)
endif()
set(_xform_bench_has_scene_graph 0)
if(EXISTS ${PROJECT_SOURCE_DIR}/include/xform/scene_graph.hpp)
    list(APPEND _xform_bench_sources bench_scene_graph.cpp)
    set(_xform_bench_has_scene_graph 1)
endif()
set(_xform_bench_has_batch 0)
if(EXISTS ${PROJECT_SOURCE_DIR}/include/xform/batch.hpp)
    list(APPEND _xform_bench_sources bench_batch.cpp)
    set(_xform_bench_has_batch 1)
endif()
set(_xform_bench_has_spline 0)
if(_xform_bench_has_interpolate AND EXISTS ${PROJECT_SOURCE_DIR}/include/xform/spline.hpp)
    set(_xform_bench_has_spline 1)
endif()

# The double-precision benchmarks widen the harness's float inputs on purpose (braced float ->
# double initializers, which Clang's -Wdouble-promotion flags and GCC's does not): off for the
# benchmark sources under Clang (a source property, so it comes after xform_warnings' flags).
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    set_property(SOURCE ${_xform_bench_sources} APPEND PROPERTY COMPILE_OPTIONS -Wno-double-promotion)
endif()

# GLM_ENABLE_EXPERIMENTAL (for gtx/euler_angles.hpp: eulerAngleX/Y/Z/XYZ, extractEulerAngleXYZ)
# in every binary and translation unit alike; it enables headers and changes no type.
function(xform_add_benchmark name impl)
    add_executable(${name} ${_xform_bench_sources})
    target_link_libraries(${name} PRIVATE xform::xform glm::glm benchmark::benchmark xform_warnings)
    target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_BINARY_DIR}/generated)
    target_compile_options(${name} PRIVATE ${_xform_bench_opts})
    target_compile_definitions(${name} PRIVATE XFORM_BENCH_IMPL_${impl}=1 GLM_ENABLE_EXPERIMENTAL
                               XFORM_BENCH_HAS_ROTATION=${_xform_bench_has_rotation}
                               XFORM_BENCH_HAS_TRANSFORMS=${_xform_bench_has_transforms}
                               XFORM_BENCH_HAS_EULER=${_xform_bench_has_euler}
                               XFORM_BENCH_HAS_LIE=${_xform_bench_has_lie}
                               XFORM_BENCH_HAS_INTERPOLATE=${_xform_bench_has_interpolate}
                               XFORM_BENCH_HAS_HIERARCHY=${_xform_bench_has_hierarchy}
                               XFORM_BENCH_HAS_SCENE_GRAPH=${_xform_bench_has_scene_graph}
                               XFORM_BENCH_HAS_BATCH=${_xform_bench_has_batch}
                               XFORM_BENCH_HAS_SPLINE=${_xform_bench_has_spline})
endfunction()

xform_add_benchmark(bench_xform XFORM)
xform_add_benchmark(bench_glm GLM)
xform_add_benchmark(bench_glm_simd GLM_SIMD)
target_compile_definitions(bench_glm_simd PRIVATE GLM_FORCE_INTRINSICS GLM_FORCE_DEFAULT_ALIGNED_GENTYPES)

add_custom_target(xform_benchmarks DEPENDS bench_xform bench_glm bench_glm_simd)

# A smoke test (ctest label `bench`): every benchmark of the three binaries runs briefly, its
# outputs are finite, and xform's results agree with GLM's (checksums, scripts/bench_table.py
# --check). The times it prints mean nothing; scripts/bench.sh measures. The hierarchy and
# scene-graph ops run one pass each (--max_passes=1), but still build their 1M-node fixtures:
# about 20 s of the test on two cores.
if(BUILD_TESTING OR XFORM_BUILD_TESTS OR XFORM_BUILD_EXAMPLES)
    find_package(Python3 COMPONENTS Interpreter QUIET)
    if(Python3_Interpreter_FOUND)
        add_test(NAME bench.smoke
                 COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/bench_table.py --check
                         --run $<TARGET_FILE:bench_xform> $<TARGET_FILE:bench_glm> $<TARGET_FILE:bench_glm_simd>
                         -- --benchmark_min_time=0.002 --pool_blocks=2 --max_passes=1)
        set_tests_properties(bench.smoke PROPERTIES LABELS bench TIMEOUT 120)
    endif()
endif()
