# Runtime benchmarks: solvers on the paper experiment.
add_executable(bench_runtime bench_runtime.cpp)
target_link_libraries(bench_runtime PRIVATE derive_runtime derive_warnings)
target_include_directories(bench_runtime PRIVATE ${PROJECT_SOURCE_DIR}/generated)
