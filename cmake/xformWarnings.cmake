# Warning flags for xform's own targets (tests, benchmarks, examples, standalone-header checks):
# warnings are errors. scripts/check-headers.sh uses the same list; keep them in step.
set(XFORM_WARNING_FLAGS)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    set(XFORM_WARNING_FLAGS
        -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wsign-conversion -Wdouble-promotion -Werror)
elseif(MSVC)
    set(XFORM_WARNING_FLAGS /W4 /WX /permissive-)
endif()

if(NOT TARGET xform_warnings)
    add_library(xform_warnings INTERFACE)
    target_compile_options(xform_warnings INTERFACE ${XFORM_WARNING_FLAGS})
endif()
