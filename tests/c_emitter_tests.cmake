# The C emitter (issue 12, item 4): every model of derive/models and test models of each kind
# (world form, tree form unrolled and as loops along a chain and a tree, a URDF) generated as C99, compiled under strict
# ISO C flags, and compared function by function with the C++ header of the same model.
enable_language(C)

set(derive_c_models
  ${PROJECT_SOURCE_DIR}/derive/models/furuta_paper.toml
  ${PROJECT_SOURCE_DIR}/derive/models/furuta_full.toml
  ${PROJECT_SOURCE_DIR}/derive/models/furuta_tree.toml
  ${PROJECT_SOURCE_DIR}/derive/models/rotary_double_pendulum.toml
  ${PROJECT_SOURCE_DIR}/derive/models/furuta_rig.toml             # damping and a DC motor's input map
  ${CMAKE_CURRENT_SOURCE_DIR}/data/damped_pendulum.toml           # smoothed Coulomb friction (sqrt, pow)
  ${CMAKE_CURRENT_SOURCE_DIR}/data/chain_planar_9_driven.toml     # loop form with input maps and dissipation
  ${CMAKE_CURRENT_SOURCE_DIR}/data/slider.toml                    # one coordinate; energies miss arguments
  ${CMAKE_CURRENT_SOURCE_DIR}/data/cart_double_pendulum.toml      # world form, nq = 3
  ${CMAKE_CURRENT_SOURCE_DIR}/data/cart_double_pendulum_tree.toml # tree with a prismatic joint: recursive
  ${CMAKE_CURRENT_SOURCE_DIR}/data/chain_spatial_12.toml          # recursive, loop form (nq > 8)
  ${CMAKE_CURRENT_SOURCE_DIR}/data/tree_branched_9.toml           # loop form along a branched tree
  ${CMAKE_CURRENT_SOURCE_DIR}/data/urdf/features.urdf)            # a URDF (as urdf_features: glibc has a features.h)
set(derive_c_flags -std=c99 -Wall -Wextra -Werror -pedantic)

derive_add_test(test_c_emitter)
set(derive_c_dir ${CMAKE_CURRENT_BINARY_DIR}/derive_generated/test_c_emitter)
set(derive_c_sources)
foreach(model IN LISTS derive_c_models)
  get_filename_component(stem ${model} NAME_WE)
  if(stem STREQUAL "features")
    set(stem urdf_features)
  endif()
  derive_generate(TARGET test_c_emitter MODEL ${model} NAMESPACE ${stem})     # <stem>.hpp
  derive_generate(TARGET test_c_emitter MODEL ${model} NAMESPACE ${stem} C)   # <stem>.h, <stem>.c
  list(APPEND derive_c_sources ${derive_c_dir}/${stem}.c)
endforeach()
set_source_files_properties(${derive_c_sources} PROPERTIES COMPILE_OPTIONS "${derive_c_flags}")

# The same files under the same flags by each compiler directly (no CMake flags in between).
add_test(NAME "generated C compiles clean with gcc -std=c99 -pedantic"
         COMMAND gcc ${derive_c_flags} -Wshadow -Wconversion -fsyntax-only ${derive_c_sources})
find_program(CLANG clang)
if(CLANG)
  add_test(NAME "generated C compiles clean with clang -std=c99 -pedantic"
           COMMAND ${CLANG} ${derive_c_flags} -Wshadow -Wconversion -fsyntax-only ${derive_c_sources})
endif()

# The CUDA macro: what nvcc would see, by the preprocessor with stand-ins for its keywords, and a
# compile with them standing for attributes (nvcc itself is not on these machines).
derive_add_test(test_host_device)
add_dependencies(test_host_device test_c_emitter)  # chain_spatial_12.hpp, the loop form
target_compile_definitions(test_host_device PRIVATE DERIVE_C_EMITTER_GENERATED="${derive_c_dir}")
add_test(NAME "generated headers compile with the CUDA qualifiers as attributes"
         COMMAND g++ -std=c++17 -fsyntax-only -Wall -Wextra -Wshadow -Wconversion -Werror -D__CUDACC__
                 "-D__host__=__attribute__((nothrow))" "-D__device__=__attribute__((cold))"
                 -I${PROJECT_SOURCE_DIR}/generated -I${CMAKE_CURRENT_SOURCE_DIR} -I${derive_c_dir}
                 ${CMAKE_CURRENT_SOURCE_DIR}/host_device_standin.cpp)
