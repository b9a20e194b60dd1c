# ctest case packaging.subdir: configure, build and run tests/packaging/subdir_consumer, which
# uses xform through add_subdirectory on the source tree with xform's defaults (xform then
# builds no tests, benchmarks or examples and installs nothing; the consumer checks that).
include("${CMAKE_CURRENT_LIST_DIR}/common.cmake")

set(build "${WORK_DIR}/build")
xform_step("configure subdir consumer" COMMAND "${CMAKE_COMMAND}"
    -S "${XFORM_SOURCE_DIR}/tests/packaging/subdir_consumer" -B "${build}" ${XFORM_NESTED_ARGS}
    "-DXFORM_SOURCE_DIR=${XFORM_SOURCE_DIR}")
xform_step("build subdir consumer" COMMAND "${CMAKE_COMMAND}" --build "${build}" --config "${CONFIG}")
xform_step("run subdir consumer" COMMAND "${XFORM_CTEST_COMMAND}" --output-on-failure -C "${CONFIG}"
    WORKING_DIRECTORY "${build}")
message(STATUS "[xform packaging] add_subdirectory consumer: OK")
