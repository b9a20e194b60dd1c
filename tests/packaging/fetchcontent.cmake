# ctest case packaging.fetchcontent: configure, build and run tests/packaging/fetchcontent_consumer,
# which gets xform with FetchContent_Declare(xform SOURCE_DIR <this source tree>) and
# FetchContent_MakeAvailable, the path handed in with -D. No download method is declared, so
# FetchContent uses the tree as it is and needs no network.
include("${CMAKE_CURRENT_LIST_DIR}/common.cmake")

set(build "${WORK_DIR}/build")
xform_step("configure FetchContent consumer" COMMAND "${CMAKE_COMMAND}"
    -S "${XFORM_SOURCE_DIR}/tests/packaging/fetchcontent_consumer" -B "${build}" ${XFORM_NESTED_ARGS}
    "-DXFORM_FETCH_SOURCE_DIR=${XFORM_SOURCE_DIR}" -DFETCHCONTENT_QUIET=OFF)
xform_step("build FetchContent consumer" COMMAND "${CMAKE_COMMAND}" --build "${build}" --config "${CONFIG}")
xform_step("run FetchContent consumer" COMMAND "${XFORM_CTEST_COMMAND}" --output-on-failure -C "${CONFIG}"
    WORKING_DIRECTORY "${build}")
message(STATUS "[xform packaging] FetchContent consumer: OK")
