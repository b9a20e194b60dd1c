# The xform conformance suite. Each tests/test_*.cpp is one executable; every GoogleTest case
# becomes a ctest case with the label `conformance`. tests/sweep_*.cpp are long sweeps (millions
# of samples) labelled `sweep`, which the default CI command excludes (ctest -LE sweep).
find_package(GTest REQUIRED)
find_package(glm REQUIRED CONFIG)
include(GoogleTest)

add_library(xform_test_support INTERFACE)
target_include_directories(xform_test_support INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(xform_test_support INTERFACE xform::xform glm::glm GTest::gtest GTest::gtest_main xform_warnings)
target_compile_definitions(xform_test_support INTERFACE
    XFORM_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    GLM_FORCE_CXX17 GLM_ENABLE_EXPERIMENTAL)

file(GLOB XFORM_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
file(GLOB XFORM_SWEEP_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/sweep_*.cpp)

function(xform_add_test_executable src label)
    get_filename_component(name ${src} NAME_WE)
    add_executable(${name} ${src})
    target_link_libraries(${name} PRIVATE xform_test_support)
    gtest_discover_tests(${name} PROPERTIES LABELS ${label} DISCOVERY_TIMEOUT 60)
endfunction()

foreach(src ${XFORM_TEST_SOURCES})
    xform_add_test_executable(${src} conformance)
endforeach()
# XFORM_BUILD_SWEEPS=OFF (the sanitizer CI tiers, which run neither) leaves out the sweeps and the
# accuracy report below: they are the heaviest translation units to instrument.
if(XFORM_BUILD_SWEEPS)
    foreach(src ${XFORM_SWEEP_SOURCES})
        xform_add_test_executable(${src} sweep)
    endforeach()
endif()

# Further ctest cases (packaging, standalone headers, fast-math warning) live here:
include(${CMAKE_CURRENT_SOURCE_DIR}/extra_tests.cmake OPTIONAL)

# docs/accuracy.md generator: cmake --build <build> --target accuracy_md
if(XFORM_BUILD_SWEEPS)
    add_executable(accuracy_report accuracy_report.cpp)
    target_link_libraries(accuracy_report PRIVATE xform_test_support)
    add_custom_target(accuracy_md
        COMMAND accuracy_report ${PROJECT_SOURCE_DIR}/docs/accuracy.md
        DEPENDS accuracy_report
        COMMENT "Regenerating docs/accuracy.md")
endif()
