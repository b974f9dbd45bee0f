# workcell_add_test(NAME SOURCE [LIBS lib...])
# One line per test: builds SOURCE against GoogleTest and the given libraries and registers it
# with CTest. Tests find the repository (models, scenes) and ../shared through compile definitions.
# Each test program writes GoogleTest XML to ${CMAKE_BINARY_DIR}/test-results/NAME.xml, from which
# scripts/test.sh counts and names the skipped test cases.
function(workcell_add_test name source)
  cmake_parse_arguments(ARG "" "" "LIBS" ${ARGN})
  add_executable(${name} ${source})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    WORKCELL_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    WORKCELL_SHARED_DIR="${PROJECT_SOURCE_DIR}/../shared"
    WORKCELL_BINARY="$<TARGET_FILE:workcell>")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES
    LABELS gtest
    ENVIRONMENT "GTEST_OUTPUT=xml:${CMAKE_BINARY_DIR}/test-results/")
endfunction()
