// The Lagrangian formulation's generated code: the symbolic M, C, G and their derivatives, optimized and emitted.
#pragma once

#include "codegen/codegen.hpp"
#include "mechanics/mechanics.hpp"

namespace derive {

/// The files of `model` from its symbolic mechanics: byte-identical for the same model, whatever
/// the process, working folder, locale or order of declarations in the model file. Checks
/// nothing: generate() refuses a singular or indefinite M before calling it.
GeneratedHeader generate_header(const Model& model, const Mechanics& mech, const GenerateOptions& options);

}  // namespace derive
