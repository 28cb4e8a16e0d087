# Generated code under strict warnings (-Wconversion, -Wsign-conversion, -Werror), with g++
# and clang++: each corpus includes the headers the tests above generate, for float and double.
set(generated ${CMAKE_CURRENT_BINARY_DIR}/derive_generated)
derive_add_compile_test("generated headers" SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/compile/generated_warnings.cpp
                        FLAGS -I${PROJECT_SOURCE_DIR}/generated -I${generated}/test_generated_code)
derive_add_compile_test("hand-derived models and the compile corpora"
                        SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/compile/hand_derived_models_warnings.cpp
                        FLAGS -I${generated}/test_hand_derived_models)
derive_add_compile_test("dissipation headers" SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/compile/dissipation_warnings.cpp
                        FLAGS -I${PROJECT_SOURCE_DIR}/generated -I${generated}/test_dissipation)
if(DERIVE_HAVE_MUJOCO)
  derive_add_compile_test("recursive headers" SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/compile/recursive_warnings.cpp
                          FLAGS -I${generated}/test_recursive_code)
  derive_add_compile_test("headers generated from URDF files" SOURCE ${CMAKE_CURRENT_SOURCE_DIR}/compile/urdf_warnings.cpp
                          FLAGS -I${generated}/test_urdf_generated)
endif()

# The generated C (cli/tests.cmake) by each C compiler directly, no CMake flags in between.
add_test(NAME "generated C compiles clean with gcc -std=c99 -pedantic"
         COMMAND gcc ${derive_c_flags} -Wshadow -Wconversion -fsyntax-only ${derive_c_sources})
find_program(CLANG clang)
if(CLANG)
  add_test(NAME "generated C compiles clean with clang -std=c99 -pedantic"
           COMMAND ${CLANG} ${derive_c_flags} -Wshadow -Wconversion -fsyntax-only ${derive_c_sources})
endif()

# The CUDA macro: what nvcc would see, by the preprocessor with stand-ins for its keywords, and a
# compile with them standing for attributes (nvcc itself is not on these machines).
derive_add_test(compile/test_host_device)
add_dependencies(test_host_device test_c_emitter)  # chain_spatial_12.hpp, the loop form
target_compile_definitions(test_host_device PRIVATE DERIVE_C_EMITTER_GENERATED="${derive_c_dir}")
add_test(NAME "generated headers compile with the CUDA qualifiers as attributes"
         COMMAND g++ -std=c++17 -fsyntax-only -Wall -Wextra -Wshadow -Wconversion -Werror -D__CUDACC__
                 "-D__host__=__attribute__((nothrow))" "-D__device__=__attribute__((cold))"
                 -I${PROJECT_SOURCE_DIR}/generated -I${DERIVE_TEST_SUPPORT} -I${derive_c_dir}
                 ${CMAKE_CURRENT_SOURCE_DIR}/compile/host_device_standin.cpp)
