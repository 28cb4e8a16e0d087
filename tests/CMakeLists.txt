# Tests: doctest executables registered with CTest, one file an idea.
find_package(doctest REQUIRED)
include(${doctest_DIR}/doctest.cmake)

add_library(derive_test_main STATIC test_main.cpp)
target_link_libraries(derive_test_main PUBLIC doctest::doctest)
target_compile_definitions(derive_test_main PUBLIC
  DERIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  DERIVE_BINARY="$<TARGET_FILE:derive>")

function(derive_add_test name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_libraries(${name} PRIVATE derive_test_main derive_lib derive_warnings)
  add_dependencies(${name} derive)
  doctest_discover_tests(${name})
endfunction()

derive_add_test(test_expression_parser)
derive_add_test(test_model_file)
derive_add_test(test_mechanics)
derive_add_test(test_paper_check)
derive_add_test(test_cli)
