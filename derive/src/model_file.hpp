// Reading a model file (TOML) into a validated Model.
#pragma once

#include <string>

#include "identifiers.hpp"
#include "model.hpp"

namespace derive {

/// Largest model file accepted; real models are a few kilobytes.
inline constexpr std::size_t max_model_file_bytes = 4u << 20;

/// Reads and validates the model file at `path`. Every problem is an InputError that names
/// the file, line and column. `display_path` is the name used in messages.
Model load_model_file(const std::string& path);

/// Same, from text already in memory (used by tests and the fuzzer).
Model load_model_text(const std::string& text, const std::string& display_path);

/// Reads a whole file with the size limit; errors name the file.
std::string read_input_file(const std::string& path, std::size_t max_bytes);

}  // namespace derive
