# libFuzzer target: model text -> validation -> derivation -> checks -> emission, all in memory.
# Configure with clang++:  cmake -S . -B build-fuzz -DCMAKE_CXX_COMPILER=clang++ -DDERIVE_BUILD_FUZZERS=ON
add_executable(fuzz_model fuzz_model.cpp)
target_compile_options(fuzz_model PRIVATE -fsanitize=fuzzer)
target_link_options(fuzz_model PRIVATE -fsanitize=fuzzer)
target_link_libraries(fuzz_model PRIVATE derive_lib)
