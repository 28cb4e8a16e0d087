# Examples: the paper's Section 7 experiment, simulated from generated code.
add_executable(paper_experiment paper_experiment/main.cpp paper_experiment/models.cpp paper_experiment/plots.cpp)
target_link_libraries(paper_experiment PRIVATE derive_runtime CLI11::CLI11 derive_warnings)
# The models are generated from derive/models at build time: edit a model file, rebuild, rerun.
foreach(model furuta_paper furuta_full)
  derive_generate(TARGET paper_experiment MODEL ${PROJECT_SOURCE_DIR}/derive/models/${model}.toml)
endforeach()

if(DERIVE_HAVE_MUJOCO)
  add_executable(model_comparison model_comparison/main.cpp)
  target_link_libraries(model_comparison PRIVATE derive_runtime derive_validation CLI11::CLI11 derive_warnings)
  foreach(model furuta_paper furuta_full)
    derive_generate(TARGET model_comparison MODEL ${PROJECT_SOURCE_DIR}/derive/models/${model}.toml)
  endforeach()
endif()
