# Benchmarks (not tests): each prints its measurements and their ratios from one run.
find_package(benchmark REQUIRED)

add_executable(bench_generated_code bench_generated_code.cpp hand_written_furuta.hpp)
target_link_libraries(bench_generated_code PRIVATE benchmark::benchmark derive_warnings)
target_include_directories(bench_generated_code PRIVATE ${PROJECT_SOURCE_DIR}/generated)
target_compile_definitions(bench_generated_code PRIVATE
  DERIVE_BINARY="$<TARGET_FILE:derive>" DERIVE_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
target_compile_options(bench_generated_code PRIVATE -O2)
derive_generate(TARGET bench_generated_code MODEL ${PROJECT_SOURCE_DIR}/derive/models/furuta_paper.toml
                NAMESPACE furuta_paper_nocse OPTIONS --no-cse)
derive_generate(TARGET bench_generated_code MODEL ${PROJECT_SOURCE_DIR}/derive/models/furuta_paper.toml
                NAMESPACE furuta_paper_ldlt OPTIONS --solve ldlt)
add_dependencies(bench_generated_code derive)

include(runtime.cmake)
