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
derive_add_test(test_units)
derive_add_test(test_mechanics)
derive_add_test(test_paper_check)
derive_add_test(test_cli)
derive_add_test(test_bad_models)
derive_add_test(test_generated_files)
derive_add_test(test_header_text)
derive_add_test(test_output_files)
derive_add_test(test_limits)

# Generated code: the checked-in header, and variants generated at build time by
# derive_generate() (the CMake function users call for their own models).
find_package(Eigen3 REQUIRED NO_MODULE)
derive_add_test(test_generated_code)
target_include_directories(test_generated_code PRIVATE ${PROJECT_SOURCE_DIR}/generated ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(test_generated_code PRIVATE Eigen3::Eigen derive_runtime)
derive_generate(TARGET test_generated_code MODEL ${PROJECT_SOURCE_DIR}/derive/models/furuta_paper.toml
                NAMESPACE furuta_paper_nocse OPTIONS --no-cse)
derive_generate(TARGET test_generated_code MODEL ${PROJECT_SOURCE_DIR}/derive/models/furuta_paper.toml
                NAMESPACE furuta_paper_ldlt OPTIONS --solve ldlt)
derive_generate(TARGET test_generated_code MODEL ${CMAKE_CURRENT_SOURCE_DIR}/data/cart_double_pendulum.toml)
derive_generate(TARGET test_generated_code MODEL ${CMAKE_CURRENT_SOURCE_DIR}/data/slider.toml)
derive_generate(TARGET test_generated_code MODEL ${CMAKE_CURRENT_SOURCE_DIR}/data/header_words.toml)
derive_generate(TARGET test_generated_code MODEL ${CMAKE_CURRENT_SOURCE_DIR}/data/cart_double_pendulum.toml
                NAMESPACE cart_double_pendulum_ldlt OPTIONS --solve ldlt)

# The generated headers compile clean under strict warnings, with g++ and with clang++.
set(strict_flags -std=c++17 -fsyntax-only -Wall -Wextra -Wshadow -Wconversion -Wsign-conversion -Werror
    -I${PROJECT_SOURCE_DIR}/generated -I${CMAKE_CURRENT_SOURCE_DIR}
    -I${CMAKE_CURRENT_BINARY_DIR}/derive_generated/test_generated_code)  # test models, made by test_generated_code
add_test(NAME "generated headers compile clean with g++" COMMAND g++ ${strict_flags} ${CMAKE_CURRENT_SOURCE_DIR}/generated_warnings.cpp)
find_program(CLANGXX clang++)
if(CLANGXX)
  add_test(NAME "generated headers compile clean with clang++" COMMAND ${CLANGXX} ${strict_flags} ${CMAKE_CURRENT_SOURCE_DIR}/generated_warnings.cpp)
endif()

# Issue 11: new models against hand derivations (through their generated headers too), and a
# compile corpus of every function and operator the parser accepts, under strict warnings.
derive_add_test(test_new_models)
# Issue 11 item 7: coordinate singularities of M (spherical pendulum, polar coordinates).
derive_add_test(test_singularities)
target_include_directories(test_new_models PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
foreach(model spring_pendulum slider_crank polar_point_mass spherical_pendulum bead_on_curve)
  derive_generate(TARGET test_new_models MODEL ${CMAKE_CURRENT_SOURCE_DIR}/data/${model}.toml)
endforeach()
# The compile corpora are large on purpose: corpus_operators takes 2-3 s in Release and about
# 10 s with the sanitizers' derive (measured), the default --max-seconds; they get 300 s.
foreach(model corpus_functions corpus_operators)
  derive_generate(TARGET test_new_models MODEL ${CMAKE_CURRENT_SOURCE_DIR}/data/${model}.toml OPTIONS --max-seconds 300)
endforeach()
set(new_models_flags -std=c++17 -fsyntax-only -Wall -Wextra -Wshadow -Wconversion -Wsign-conversion -Werror
    -I${CMAKE_CURRENT_SOURCE_DIR} -I${CMAKE_CURRENT_BINARY_DIR}/derive_generated/test_new_models)
add_test(NAME "new models and the compile corpus compile clean with g++" COMMAND g++ ${new_models_flags} ${CMAKE_CURRENT_SOURCE_DIR}/new_models_warnings.cpp)
if(CLANGXX)
  add_test(NAME "new models and the compile corpus compile clean with clang++" COMMAND ${CLANGXX} ${new_models_flags} ${CMAKE_CURRENT_SOURCE_DIR}/new_models_warnings.cpp)
endif()

# The recursive formulation (issue 9): against the Lagrangian one, tree against world form,
# generated code against exact derivatives, and a 12-joint chain against MuJoCo.
derive_add_test(test_recursive)
if(DERIVE_HAVE_MUJOCO)
  derive_add_test(test_recursive_code)
  target_include_directories(test_recursive_code PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(test_recursive_code PRIVATE Eigen3::Eigen derive_validation)
  foreach(model chain_planar_6 chain_spatial_12 cart_double_pendulum_tree)
    derive_generate(TARGET test_recursive_code MODEL ${CMAKE_CURRENT_SOURCE_DIR}/data/${model}.toml OPTIONS --formulation recursive)
  endforeach()
  add_test(NAME "recursive headers compile clean with g++"
           COMMAND g++ -std=c++17 -fsyntax-only -Wall -Wextra -Wshadow -Wconversion -Wsign-conversion -Werror
                   -I${CMAKE_CURRENT_SOURCE_DIR} -I${CMAKE_CURRENT_BINARY_DIR}/derive_generated/test_recursive_code ${CMAKE_CURRENT_SOURCE_DIR}/recursive_warnings.cpp)
  if(CLANGXX)
    add_test(NAME "recursive headers compile clean with clang++"
             COMMAND ${CLANGXX} -std=c++17 -fsyntax-only -Wall -Wextra -Wshadow -Wconversion -Wsign-conversion -Werror
                     -I${CMAKE_CURRENT_SOURCE_DIR} -I${CMAKE_CURRENT_BINARY_DIR}/derive_generated/test_recursive_code ${CMAKE_CURRENT_SOURCE_DIR}/recursive_warnings.cpp)
  endif()
endif()

# Parts of the suite kept in files of their own (one owner each).
include(runtime_tests.cmake)      # runtime, examples, control
include(urdf_tests.cmake)         # URDF import and real robots
include(packaging_tests.cmake)    # install, find_package, subprojects, Python, reports
include(c_emitter_tests.cmake)    # C output, the CUDA macro
include(dissipation_tests.cmake)  # friction, damping and input maps
