# libFuzzer harnesses (Clang only): one executable per family, each also a ctest case (label
# fuzz) that replays the committed seed corpus fuzz/corpus/<family>/ with -runs=0, so CI checks
# every seed against the invariants in a few seconds. Longer runs: scripts/fuzz.sh (docs/fuzzing.md).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(STATUS "xform: XFORM_BUILD_FUZZERS needs Clang (libFuzzer); the compiler is ${CMAKE_CXX_COMPILER_ID}: no fuzzers")
    return()
endif()

include(${PROJECT_SOURCE_DIR}/cmake/xformWarnings.cmake)

set(XFORM_FUZZ_FAMILIES matrix decompose euler exp_log quat_interp rotation_between hierarchy scene_graph)

# -fsanitize=fuzzer gives libFuzzer's main and coverage; ASan and UBSan are added unless the
# configure flags already ask for them (CI's sanitizer tier does). Contraction is off so that the
# exact (bit-for-bit) edges the doc comments promise hold as documented.
set(_xform_fuzz_sanitizers fuzzer)
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*address")
    list(APPEND _xform_fuzz_sanitizers address)
endif()
if(NOT CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*undefined")
    list(APPEND _xform_fuzz_sanitizers undefined)
endif()
string(REPLACE ";" "," _xform_fuzz_sanitizers "${_xform_fuzz_sanitizers}")

foreach(family IN LISTS XFORM_FUZZ_FAMILIES)
    set(target fuzz_${family})
    add_executable(${target} ${target}.cpp)
    target_link_libraries(${target} PRIVATE xform::xform xform_warnings)
    target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
    target_compile_options(${target} PRIVATE -fsanitize=${_xform_fuzz_sanitizers} -fno-sanitize-recover=all -ffp-contract=off -g)
    target_link_options(${target} PRIVATE -fsanitize=${_xform_fuzz_sanitizers})
    add_test(NAME fuzz_replay_${family}
             COMMAND ${target} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${family})
    set_tests_properties(fuzz_replay_${family} PROPERTIES LABELS fuzz TIMEOUT 120)
endforeach()

add_custom_target(xform_fuzzers)
foreach(family IN LISTS XFORM_FUZZ_FAMILIES)
    add_dependencies(xform_fuzzers fuzz_${family})
endforeach()
