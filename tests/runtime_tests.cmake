# Tests of the runtime and the examples.

# The runtime, on the checked-in generated header.
derive_add_test(test_runtime)
target_include_directories(test_runtime PRIVATE ${PROJECT_SOURCE_DIR}/generated)
target_link_libraries(test_runtime PRIVATE derive_runtime)

# The example as a user runs it: statistics, CSV, plots, and every failure mode.
derive_add_test(test_paper_experiment)
add_dependencies(test_paper_experiment paper_experiment)
target_compile_definitions(test_paper_experiment PRIVATE PAPER_EXPERIMENT="$<TARGET_FILE:paper_experiment>")

# The full model against MuJoCo (an independent multibody engine), when MuJoCo is installed.
if(DERIVE_HAVE_MUJOCO)
  derive_add_test(test_mujoco)
  target_include_directories(test_mujoco PRIVATE ${PROJECT_SOURCE_DIR}/generated)
  target_link_libraries(test_mujoco PRIVATE derive_runtime derive_validation)
endif()
if(DERIVE_HAVE_MUJOCO AND DERIVE_BUILD_EXAMPLES)
  derive_add_test(test_model_comparison)
  add_dependencies(test_model_comparison model_comparison)
  target_compile_definitions(test_model_comparison PRIVATE MODEL_COMPARISON="$<TARGET_FILE:model_comparison>")
endif()
