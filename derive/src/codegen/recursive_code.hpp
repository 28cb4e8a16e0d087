// The recursive formulation's generated code: tree recursions unrolled, or as loops over generated pieces.
#pragma once

#include <cstddef>

#include "codegen/codegen.hpp"
#include "model/model.hpp"

namespace derive {

/// Above this many coordinates the recursive header builds forward dynamics, C and the
/// Jacobian from loops over generated pieces instead of unrolling them (compile time).
inline constexpr std::size_t recursive_unrolled_limit = 8;

/// The files of a tree-form model from its recursive formulation (no symbolic M, C, G):
/// cost polynomial in the number of joints.
GeneratedHeader generate_recursive_header(const Model& model, const GenerateOptions& options);

}  // namespace derive
