// Reading a model file (TOML) into a validated Model.
#pragma once

#include <string>

#include "base/identifiers.hpp"
#include "model/model.hpp"

namespace derive {

/// Reads and validates a model file's text. Every problem is an InputError that names
/// `display_path`, the line and the column. (load_model() reads the file, TOML or URDF.)
Model load_model_text(const std::string& text, const std::string& display_path);

}  // namespace derive
