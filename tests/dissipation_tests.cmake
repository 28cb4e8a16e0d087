# Dissipation and input maps (issue 11): hand-derived damped and driven models in both
# formulations and the loop forms (nq > 8), generated at build time.
derive_add_test(test_dissipation)
target_include_directories(test_dissipation PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/generated)
target_link_libraries(test_dissipation PRIVATE Eigen3::Eigen derive_runtime)
foreach(model damped_pendulum geared_double_pendulum)
  derive_generate(TARGET test_dissipation MODEL ${CMAKE_CURRENT_SOURCE_DIR}/data/${model}.toml)
endforeach()
foreach(model damped_pendulum_tree chain_planar_9_driven)
  derive_generate(TARGET test_dissipation MODEL ${CMAKE_CURRENT_SOURCE_DIR}/data/${model}.toml OPTIONS --formulation recursive)
endforeach()

# Their headers compile clean under strict warnings, with g++ and with clang++.
set(dissipation_strict_flags -std=c++17 -fsyntax-only -Wall -Wextra -Wshadow -Wconversion -Wsign-conversion -Werror
    -I${PROJECT_SOURCE_DIR}/generated -I${CMAKE_CURRENT_SOURCE_DIR} -I${CMAKE_CURRENT_BINARY_DIR}/derive_generated/test_dissipation)
add_test(NAME "dissipation headers compile clean with g++" COMMAND g++ ${dissipation_strict_flags} ${CMAKE_CURRENT_SOURCE_DIR}/dissipation_warnings.cpp)
if(CLANGXX)
  add_test(NAME "dissipation headers compile clean with clang++"
           COMMAND ${CLANGXX} ${dissipation_strict_flags} ${CMAKE_CURRENT_SOURCE_DIR}/dissipation_warnings.cpp)
endif()
