# derive: the library (one layer a file, see src/) and the thin command-line program.
add_library(derive_lib STATIC
  src/diagnostics.cpp
  src/expression_parser.cpp
  src/real_constants.cpp
  src/toml_access.cpp
  src/units.cpp
  src/dimensions.cpp
  src/model.cpp
  src/identifiers.cpp
  src/generalized_forces.cpp
  src/model_file.cpp
  src/trig_canonical.cpp
  src/mechanics.cpp
  src/structural_checks.cpp
  src/printer.cpp
  src/expression_diff.cpp
  src/paper.cpp
  src/paper_diff.cpp
  src/model_diff.cpp
  src/report.cpp
  src/cse.cpp
  src/op_count.cpp
  src/linear_solve.cpp
  src/codegen.cpp
  src/atomic_write.cpp
  src/program.cpp
  src/tree.cpp
  src/recursive_dynamics.cpp
  src/function_code.cpp
  src/emit_cpp.cpp
  src/emit_c.cpp
  src/numeric_checks.cpp
  src/singularities.cpp
  src/time_budget.cpp
  src/urdf_import.cpp
  src/import_command.cpp
  src/commands.cpp
)
find_package(Threads REQUIRED)
target_include_directories(derive_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
# The one file writer, header-only in the runtime (derive_runtime/atomic_file.hpp); nothing linked.
target_include_directories(derive_lib PRIVATE ${PROJECT_SOURCE_DIR}/runtime/include)
target_link_libraries(derive_lib PUBLIC PkgConfig::GINAC PkgConfig::CLN PkgConfig::URDFDOM PkgConfig::UDUNITS Threads::Threads Eigen3::Eigen tomlplusplus::tomlplusplus
                      PRIVATE derive_warnings)
target_compile_definitions(derive_lib PUBLIC DERIVE_VERSION="${PROJECT_VERSION}")

add_executable(derive main.cpp)
target_link_libraries(derive PRIVATE derive_lib CLI11::CLI11 derive_warnings)
