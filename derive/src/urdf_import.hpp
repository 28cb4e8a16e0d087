// URDF (read with urdfdom) → a tree-form model file: the bridge from real robots' files.
#pragma once

#include <string>
#include <utility>
#include <vector>

namespace derive {

struct UrdfImport {
    std::string model_toml;  // a complete tree-form model file (see README, "Model files")
    std::vector<std::pair<std::string, std::string>> name_mapping;  // URDF name → identifier
    std::vector<std::string> warnings;                              // printed once each by the caller
};

/// Reads the URDF at `path` and writes the equivalent model file. `name` overrides the
/// model's name (empty: the robot's name made an identifier, or the file stem). Every
/// problem is an InputError naming the file and, where known, the line.
UrdfImport import_urdf_file(const std::string& path, const std::string& name = "");

/// True if `path` names a URDF file (by its extension, case-insensitive).
bool is_urdf_path(const std::string& path);

}  // namespace derive
