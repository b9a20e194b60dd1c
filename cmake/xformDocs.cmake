# The API reference, built by Doxygen from the public headers' doc comments, with README.md as
# the main page and docs/*.md as related pages:
#
#   cmake --build <build> --target docs      # HTML in <build>/api/html/index.html
#
# docs/Doxyfile.in is configured into <build>/api/Doxyfile. Every Doxygen warning (a doc comment
# error: an unknown command, a bad HTML tag, a @param that names no parameter, a broken \ref)
# fails the target (WARN_AS_ERROR = FAIL_ON_WARNINGS, Doxygen 1.9.1 or newer); undocumented
# members are not warnings. With XFORM_BUILD_TESTS the ctest case docs.doxygen (label docs)
# builds the target, so CI keeps the comments clean. Included from the top-level CMakeLists.txt.

find_package(Doxygen 1.9.1 QUIET)

set(xform_docs_default OFF)
if(XFORM_IS_TOP_LEVEL AND DOXYGEN_FOUND)
    set(xform_docs_default ON)
endif()
option(XFORM_BUILD_DOCS "Add the docs target (the Doxygen API reference) and its ctest case" ${xform_docs_default})

if(XFORM_BUILD_DOCS)
    if(NOT DOXYGEN_FOUND)
        message(STATUS "xform: Doxygen 1.9.1 or newer not found: no docs target (apt-get install doxygen)")
    else()
        set(XFORM_DOCS_OUTPUT_DIR "${PROJECT_BINARY_DIR}/api")
        set(XFORM_DOCS_INPUT
            "\"${PROJECT_SOURCE_DIR}/include/xform\" \"${PROJECT_SOURCE_DIR}/README.md\" \"${PROJECT_SOURCE_DIR}/docs\"")
        set(XFORM_DOCS_MAINPAGE "\"${PROJECT_SOURCE_DIR}/README.md\"")
        configure_file("${PROJECT_SOURCE_DIR}/docs/Doxyfile.in" "${XFORM_DOCS_OUTPUT_DIR}/Doxyfile" @ONLY)

        # xform_docs always; `docs` too unless the enclosing project has a target of that name.
        add_custom_target(xform_docs
            COMMAND Doxygen::doxygen "${XFORM_DOCS_OUTPUT_DIR}/Doxyfile"
            WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
            COMMENT "Doxygen: API reference in ${XFORM_DOCS_OUTPUT_DIR}/html"
            VERBATIM)
        set(xform_docs_target xform_docs)
        if(NOT TARGET docs)
            add_custom_target(docs)
            add_dependencies(docs xform_docs)
            set(xform_docs_target docs)
        endif()
        message(STATUS "xform: Doxygen ${DOXYGEN_VERSION}: target ${xform_docs_target} builds the API reference")

        # The ctest case builds the target in this build tree (as the standalone cases do, under
        # the same resource lock, so that two builds never run in one tree at once).
        if(XFORM_BUILD_TESTS)
            add_test(NAME docs.doxygen
                COMMAND "${CMAKE_COMMAND}" --build "${CMAKE_BINARY_DIR}" --config $<CONFIG> --target xform_docs)
            set_tests_properties(docs.doxygen PROPERTIES LABELS docs RESOURCE_LOCK xform_build_tree)
        endif()
    endif()
endif()
