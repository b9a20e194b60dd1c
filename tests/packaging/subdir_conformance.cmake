# ctest case packaging.subdir_conformance: the conformance suite as a user runs it, through
# add_subdirectory with -DXFORM_BUILD_TESTS=ON and the user's compiler and flags (here: the
# outer build's). Checks that ctest at the consumer's build root sees xform's cases, then builds
# one conformance executable (the smallest tests/test_*.cpp, to keep the case short) and runs
# `ctest -L conformance` there. Prints XFORM_SKIP (ctest: skipped) while no test_*.cpp exists.
include("${CMAKE_CURRENT_LIST_DIR}/common.cmake")

set(build "${WORK_DIR}/build")
xform_step("configure subdir consumer with XFORM_BUILD_TESTS=ON" COMMAND "${CMAKE_COMMAND}"
    -S "${XFORM_SOURCE_DIR}/tests/packaging/subdir_consumer" -B "${build}" ${XFORM_NESTED_ARGS}
    "-DXFORM_SOURCE_DIR=${XFORM_SOURCE_DIR}" -DXFORM_BUILD_TESTS=ON -DXFORM_TEST_PACKAGING=OFF)

# xform's configure-time cases must be visible from the consumer's build root.
xform_step("list tests from the consumer's root" COMMAND "${XFORM_CTEST_COMMAND}" -N -C "${CONFIG}"
    WORKING_DIRECTORY "${build}")
if(NOT XFORM_STEP_OUTPUT MATCHES "standalone\\.headers")
    message(FATAL_ERROR "ctest in the consumer's build root does not list xform's tests")
endif()

file(GLOB tests "${XFORM_SOURCE_DIR}/tests/test_*.cpp")
if(NOT tests)
    message("XFORM_SKIP: no tests/test_*.cpp yet, nothing to build")
    return()
endif()
set(smallest "")
set(smallest_size 0)
foreach(t IN LISTS tests)
    file(SIZE "${t}" size)
    if(smallest STREQUAL "" OR size LESS smallest_size)
        set(smallest "${t}")
        set(smallest_size ${size})
    endif()
endforeach()
get_filename_component(target "${smallest}" NAME_WE)

xform_step("build ${target} and the consumer" COMMAND "${CMAKE_COMMAND}" --build "${build}" --config "${CONFIG}"
    --target ${target} xform_consumer)
set(no_tests_error)
if(NOT CMAKE_VERSION VERSION_LESS 3.17)
    set(no_tests_error --no-tests=error)
endif()
xform_step("ctest -L conformance from the consumer's root" COMMAND "${XFORM_CTEST_COMMAND}" --output-on-failure
    -C "${CONFIG}" -L conformance ${no_tests_error} WORKING_DIRECTORY "${build}")
if(NOT XFORM_STEP_OUTPUT MATCHES "tests passed")
    message(FATAL_ERROR "ctest -L conformance ran no tests in the consumer's build")
endif()
message(STATUS "[xform packaging] conformance suite through add_subdirectory: OK (${target})")
