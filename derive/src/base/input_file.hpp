// Reading an input file whole, with a size limit that bounds memory before anything is parsed.
#pragma once

#include <cstddef>
#include <string>

namespace derive {

/// Largest model or paper file accepted; real ones are a few kilobytes.
inline constexpr std::size_t max_model_file_bytes = std::size_t{4} << 20;

/// Largest URDF file accepted: robot files with embedded meshes or many links run to
/// megabytes; this bounds memory only.
inline constexpr std::size_t max_urdf_file_bytes = std::size_t{64} << 20;

/// Reads a whole file with the size limit; errors are InputErrors naming the file.
std::string read_input_file(const std::string& path, std::size_t max_bytes);

}  // namespace derive
