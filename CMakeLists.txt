cmake_minimum_required(VERSION 3.25)
project(derive VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
# A subproject builds with its parent's build type; only a top-level build picks one.
if(PROJECT_IS_TOP_LEVEL AND NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# As a subproject (add_subdirectory, FetchContent) only what a parent uses is built: the derive
# tool, the runtime and derive_generate(); tests, examples, benchmarks and Python modules are
# for derive's own developers, and their dependencies are looked for only when they are ON.
option(DERIVE_BUILD_TESTS "Build the tests" ${PROJECT_IS_TOP_LEVEL})
option(DERIVE_BUILD_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(DERIVE_BUILD_BENCHMARKS "Build the benchmarks (needs Google Benchmark)" ${PROJECT_IS_TOP_LEVEL})
# Not in sanitizer builds: an instrumented module cannot be loaded into an uninstrumented python3.
set(derive_python_default ${PROJECT_IS_TOP_LEVEL})
if(DERIVE_SANITIZE OR DERIVE_BUILD_FUZZERS)
  set(derive_python_default OFF)
endif()
option(DERIVE_BUILD_PYTHON "Build a Python module for each model of derive/models into python/ (needs pybind11, NumPy)"
       ${derive_python_default})
option(DERIVE_WARNINGS_AS_ERRORS "Treat warnings as errors" OFF)
option(DERIVE_SANITIZE "Build everything with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(DERIVE_BUILD_FUZZERS "Build the libFuzzer targets (needs clang++)" OFF)
# A prebuilt derive that runs on the build machine (a host tool when cross-compiling the
# generated code and the runtime): derive_generate() runs it, and derive itself, with GiNaC and
# CLN, is not built unless the tests, benchmarks or fuzzers need it.
set(DERIVE_EXECUTABLE "" CACHE FILEPATH "A prebuilt derive for derive_generate(); derive itself is then not built")

set(derive_build_tool ON)
if(DERIVE_EXECUTABLE AND NOT (DERIVE_BUILD_TESTS OR DERIVE_BUILD_BENCHMARKS OR DERIVE_BUILD_FUZZERS))
  set(derive_build_tool OFF)
endif()

if(DERIVE_SANITIZE OR DERIVE_BUILD_FUZZERS)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g)
  add_link_options(-fsanitize=address,undefined)
endif()
if(DERIVE_BUILD_FUZZERS)
  add_compile_options(-fsanitize=fuzzer-no-link)  # coverage feedback from all of derive, not only the entry
endif()

if(derive_build_tool)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(GINAC REQUIRED IMPORTED_TARGET ginac)
  pkg_check_modules(CLN REQUIRED IMPORTED_TARGET cln)
  pkg_check_modules(URDFDOM REQUIRED IMPORTED_TARGET urdfdom)
  pkg_check_modules(UDUNITS REQUIRED IMPORTED_TARGET udunits)  # unit strings of the model file
  find_package(Eigen3 3.4 REQUIRED NO_MODULE)
  find_package(tomlplusplus REQUIRED)
endif()
if(derive_build_tool OR DERIVE_BUILD_EXAMPLES)
  find_package(CLI11 REQUIRED)
endif()

add_library(derive_warnings INTERFACE)
target_compile_options(derive_warnings INTERFACE -Wall -Wextra -Wshadow $<$<BOOL:${DERIVE_WARNINGS_AS_ERRORS}>:-Werror>)

include(cmake/DeriveGenerate.cmake)

if(derive_build_tool)
  add_subdirectory(derive)
  add_executable(derive::derive ALIAS derive)
endif()
add_subdirectory(runtime)
# The runtime's headers: from the source tree here, from include/ once installed.
set_target_properties(derive_runtime PROPERTIES EXPORT_NAME runtime INTERFACE_INCLUDE_DIRECTORIES
                      "$<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/runtime/include>;$<INSTALL_INTERFACE:include>")
add_library(derive::runtime ALIAS derive_runtime)
# The MuJoCo validation serves the tests and the examples only.
if(DERIVE_BUILD_TESTS OR DERIVE_BUILD_EXAMPLES)
  add_subdirectory(validation)
else()
  set(DERIVE_HAVE_MUJOCO OFF)
endif()
if(DERIVE_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()
if(DERIVE_BUILD_PYTHON)
  add_subdirectory(python)
endif()
if(DERIVE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(DERIVE_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(DERIVE_BUILD_FUZZERS)
  add_subdirectory(tests/fuzz)
endif()

include(cmake/install.cmake)
