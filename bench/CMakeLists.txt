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

# forward_dynamics of DART's WAM and KR5 with Params and with prepare()'s Prepared, where DART's
# data is installed (bench_prepared.cpp; docs/benchmarks.md).
set(wam_urdf /usr/share/doc/dart/data/urdf/wam/wam.urdf)
set(kr5_urdf "/usr/share/doc/dart/data/urdf/KR5/KR5 sixx R650.urdf")
if(EXISTS "${wam_urdf}" AND EXISTS "${kr5_urdf}")
  add_executable(bench_prepared bench_prepared.cpp)
  target_compile_options(bench_prepared PRIVATE -O3 -march=native)
  derive_generate(TARGET bench_prepared MODEL "${wam_urdf}" NAMESPACE bench_wam)
  derive_generate(TARGET bench_prepared MODEL "${kr5_urdf}" NAMESPACE bench_kr5)
  add_dependencies(bench_prepared derive)
endif()
