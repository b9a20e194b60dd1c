# Warning flags for xform's own targets (tests, benchmarks, examples): warnings are errors.
add_library(xform_warnings INTERFACE)
if(CMAKE_CXX_COMPILER_ID MATCHES "GNU|Clang")
    target_compile_options(xform_warnings INTERFACE
        -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wsign-conversion -Wdouble-promotion -Werror)
endif()
