# ctest cases beyond the GoogleTest conformance suite, included from tests/CMakeLists.txt:
#
#   standalone.headers        every public header <xform/*.hpp> compiles on its own (one
#                             generated TU per header, with the project's warnings as errors)
#   standalone.no_exceptions  all public headers in one TU built with -fno-exceptions
#   policy.fast_math_warning  -ffast-math makes <xform/xform.hpp> print xform's warning
#   packaging.install         cmake --install, then find_package(xform CONFIG) from a consumer
#   packaging.subdir          a consumer through add_subdirectory
#   packaging.subdir_conformance  the conformance suite through add_subdirectory + XFORM_BUILD_TESTS
#   packaging.fetchcontent    a consumer through FetchContent_Declare(SOURCE_DIR) + MakeAvailable
#   packaging.pkgconfig       cmake --install, then the installed xform.pc: the compiler with
#                             `pkg-config --cflags xform`, and pkg_check_modules(IMPORTED_TARGET)
#
# The standalone objects are EXCLUDE_FROM_ALL: their ctest cases build them (so a broken header
# shows up as a failed case with the compiler's message, not as a broken build for everyone).
# The public headers are globbed with CONFIGURE_DEPENDS, so headers added later are covered.

set(XFORM_EXTRA_BINARY_DIR "${CMAKE_CURRENT_BINARY_DIR}/extra")
set(XFORM_GNU_LIKE OFF)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    set(XFORM_GNU_LIKE ON)
endif()

# ---- standalone: each public header on its own ------------------------------------------------
file(GLOB XFORM_PUBLIC_HEADERS CONFIGURE_DEPENDS "${PROJECT_SOURCE_DIR}/include/xform/*.hpp")
list(SORT XFORM_PUBLIC_HEADERS)

# Headers that need a third-party library beside the standard library.
set(XFORM_GLM_HEADERS glm.hpp)

set(xform_plain_tus)
set(xform_glm_tus)
set(XFORM_INCLUDES "")
foreach(header IN LISTS XFORM_PUBLIC_HEADERS)
    get_filename_component(hname "${header}" NAME)
    get_filename_component(hbase "${header}" NAME_WE)
    set(XFORM_HEADER "xform/${hname}")
    set(tu "${XFORM_EXTRA_BINARY_DIR}/standalone/header_${hbase}.cpp")
    configure_file("${CMAKE_CURRENT_SOURCE_DIR}/standalone/header.cpp.in" "${tu}" @ONLY)
    string(APPEND XFORM_INCLUDES "#include <xform/${hname}>\n")
    if(hname IN_LIST XFORM_GLM_HEADERS)
        list(APPEND xform_glm_tus "${tu}")
    else()
        list(APPEND xform_plain_tus "${tu}")
    endif()
endforeach()

set(xform_standalone_targets)
if(xform_plain_tus)
    add_library(xform_standalone_headers OBJECT EXCLUDE_FROM_ALL ${xform_plain_tus})
    target_link_libraries(xform_standalone_headers PRIVATE xform::xform xform_warnings)
    list(APPEND xform_standalone_targets xform_standalone_headers)
endif()
if(xform_glm_tus)
    # GLM's include directory only where a header needs it, so that no other header can lean on it.
    add_library(xform_standalone_glm_headers OBJECT EXCLUDE_FROM_ALL ${xform_glm_tus})
    target_link_libraries(xform_standalone_glm_headers PRIVATE xform::xform glm::glm xform_warnings)
    list(APPEND xform_standalone_targets xform_standalone_glm_headers)
endif()
if(xform_standalone_targets)
    add_test(NAME standalone.headers
        COMMAND "${CMAKE_COMMAND}" --build "${CMAKE_BINARY_DIR}" --config $<CONFIG> --target ${xform_standalone_targets})
    set_tests_properties(standalone.headers PROPERTIES LABELS standalone RESOURCE_LOCK xform_build_tree)
endif()

# ---- standalone: -fno-exceptions ---------------------------------------------------------------
if(XFORM_GNU_LIKE AND XFORM_PUBLIC_HEADERS)
    configure_file("${CMAKE_CURRENT_SOURCE_DIR}/standalone/all_headers.cpp.in"
        "${XFORM_EXTRA_BINARY_DIR}/standalone/all_headers_no_exceptions.cpp" @ONLY)
    add_library(xform_no_exceptions OBJECT EXCLUDE_FROM_ALL
        "${XFORM_EXTRA_BINARY_DIR}/standalone/all_headers_no_exceptions.cpp")
    target_link_libraries(xform_no_exceptions PRIVATE xform::xform glm::glm xform_warnings)
    target_compile_options(xform_no_exceptions PRIVATE -fno-exceptions)
    add_test(NAME standalone.no_exceptions
        COMMAND "${CMAKE_COMMAND}" --build "${CMAKE_BINARY_DIR}" --config $<CONFIG> --target xform_no_exceptions)
    set_tests_properties(standalone.no_exceptions PROPERTIES LABELS standalone RESOURCE_LOCK xform_build_tree)
endif()

# ---- policy: the fast-math warning -------------------------------------------------------------
if(XFORM_GNU_LIKE)
    if(CMAKE_CXX_STANDARD)
        set(xform_std "c++${CMAKE_CXX_STANDARD}")
    else()
        set(xform_std "c++17")
    endif()
    add_test(NAME policy.fast_math_warning
        COMMAND "${CMAKE_COMMAND}" "-DCXX=${CMAKE_CXX_COMPILER}" "-DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include"
                "-DSTD=${xform_std}" "-DWORK_DIR=${XFORM_EXTRA_BINARY_DIR}/policy"
                -P "${CMAKE_CURRENT_SOURCE_DIR}/standalone/check_fast_math.cmake")
    set_tests_properties(policy.fast_math_warning PROPERTIES LABELS policy)
endif()

# ---- packaging: install + find_package, add_subdirectory, FetchContent, pkg-config ------------
if(XFORM_TEST_PACKAGING)
    if(CMAKE_BUILD_TYPE)
        string(TOUPPER "${CMAKE_BUILD_TYPE}" xform_cfg_upper)
        set(XFORM_CXX_FLAGS_CONFIG "${CMAKE_CXX_FLAGS_${xform_cfg_upper}}")
    endif()
    set(xform_settings "${XFORM_EXTRA_BINARY_DIR}/packaging/settings.cmake")
    configure_file("${CMAKE_CURRENT_SOURCE_DIR}/packaging/settings.cmake.in" "${xform_settings}" @ONLY)

    foreach(case install subdir subdir_conformance fetchcontent pkgconfig)
        add_test(NAME packaging.${case}
            COMMAND "${CMAKE_COMMAND}" "-DSETTINGS=${xform_settings}" -DCONFIG=$<CONFIG>
                    "-DWORK_DIR=${XFORM_EXTRA_BINARY_DIR}/packaging/${case}"
                    -P "${CMAKE_CURRENT_SOURCE_DIR}/packaging/${case}.cmake")
        set_tests_properties(packaging.${case} PROPERTIES LABELS packaging TIMEOUT 900
            SKIP_REGULAR_EXPRESSION "XFORM_SKIP:")
    endforeach()
endif()

# ---- format: <xform/format.hpp> with libc++'s <format> ------------------------------------------
#   format.libcxx   tests/standalone/format_libcxx.cpp built with clang++-16 -stdlib=libc++
#                   -fexperimental-library -std=c++20 and the warnings as errors, then run: exact
#                   strings, and equality with operator<<. Skipped without clang++-16 or libc++.
# (With libstdc++ 12, which has no <format>, the header is empty; standalone.headers covers that.)
find_program(XFORM_FORMAT_CXX NAMES clang++-16 DOC "clang++ with libc++ 16, for the format.libcxx ctest case")
set(xform_format_warnings "")
if(XFORM_GNU_LIKE)
    string(REPLACE ";" " " xform_format_warnings "${XFORM_WARNING_FLAGS}")
endif()
add_test(NAME format.libcxx
    COMMAND "${CMAKE_COMMAND}" "-DCXX=${XFORM_FORMAT_CXX}" "-DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include"
            "-DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/standalone/format_libcxx.cpp"
            "-DWORK_DIR=${XFORM_EXTRA_BINARY_DIR}/format" "-DWARNINGS=${xform_format_warnings}"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/standalone/check_format.cmake")
set_tests_properties(format.libcxx PROPERTIES LABELS format SKIP_REGULAR_EXPRESSION "XFORM_SKIP:")

# ---- cuda: every header as device code, and a kernel that uses the library ---------------------
# clang++ -x cuda --cuda-device-only -nocudainc -nocudalib (no CUDA install needed) and, where the
# machine has it, nvcc; see tests/cuda/check_cuda.cmake. CUDACXX or XFORM_NVCC picks another nvcc.
find_program(XFORM_CUDA_CLANG NAMES clang++-16 clang++ DOC "clang++ for the CUDA device-compile check")
if(DEFINED ENV{CUDACXX} AND NOT XFORM_NVCC)
    set(XFORM_NVCC "$ENV{CUDACXX}" CACHE FILEPATH "nvcc for the CUDA device-compile check")
endif()
find_program(XFORM_NVCC nvcc HINTS ENV CUDA_PATH PATH_SUFFIXES bin PATHS /usr/local/cuda/bin
    DOC "nvcc for the CUDA device-compile check")
set(xform_cuda_clang "")
if(XFORM_CUDA_CLANG)
    set(xform_cuda_clang "${XFORM_CUDA_CLANG}")
endif()
set(xform_cuda_nvcc "")
if(XFORM_NVCC)
    set(xform_cuda_nvcc "${XFORM_NVCC}")
endif()
set(xform_cuda_host "")
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    set(xform_cuda_host "${CMAKE_CXX_COMPILER}")
endif()
add_test(NAME cuda.device_compile
    COMMAND "${CMAKE_COMMAND}" "-DSOURCE_DIR=${PROJECT_SOURCE_DIR}" "-DWORK_DIR=${XFORM_EXTRA_BINARY_DIR}/cuda"
            "-DCLANG=${xform_cuda_clang}" "-DNVCC=${xform_cuda_nvcc}" "-DHOST_CXX=${xform_cuda_host}"
            -P "${CMAKE_CURRENT_SOURCE_DIR}/cuda/check_cuda.cmake")
set_tests_properties(cuda.device_compile PROPERTIES LABELS cuda TIMEOUT 600 SKIP_REGULAR_EXPRESSION "XFORM_SKIP:")
