// URDF (read with urdfdom) → a tree-form model file: the bridge from real robots' files.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "base/diagnostics.hpp"

namespace derive {

/// The velocity over which a URDF joint's <dynamics friction> (a hard ±f) changes sign in the
/// model's smoothed Coulomb friction f v/√(v² + ε²), in rad/s or m/s: the parameter eps_<joint>.
inline constexpr double urdf_coulomb_smoothing = 0.01;

/// One renamed or mapped name: URDF's spelling, what it became, and of what kind
/// ("robot", "joint", "link"); for a moving joint `to` is the coordinate (its input is
/// tau_<coordinate>).
struct UrdfName {
    std::string kind, from, to;
};

struct UrdfImport {
    std::string model_toml;  // a complete tree-form model file (see README, "Model files")
    std::vector<std::pair<std::string, std::string>> name_mapping;  // URDF name → identifier
    std::vector<UrdfName> names;                                    // the same, with kinds, in document order
    std::vector<Diagnostic> diagnostics;  // warnings with their URDF positions, for the caller to print
    std::string model_name;             // the namespace of the generated code
    std::vector<int> source_lines;      // for line k + 1 of model_toml, the URDF line it came from (0: none)

    /// The URDF line a line of model_toml came from (0 when none or out of range), for
    /// messages about the model that should point into the URDF.
    int urdf_line(int toml_line) const {
        return toml_line >= 1 && static_cast<std::size_t>(toml_line) <= source_lines.size() ? source_lines[static_cast<std::size_t>(toml_line - 1)] : 0;
    }
    std::size_t coordinates = 0, bodies = 0, parameters = 0;
};

/// Reads the URDF at `path` and writes the equivalent model file. `name` overrides the
/// model's name (empty: the robot's name made an identifier, or the file stem). Every
/// problem is an InputError naming the file and, where known, the line.
///
/// What the model file holds: the root link is the world (welded, as MuJoCo and Pinocchio
/// do by default), every other link a body whose joint is the URDF joint that has it as
/// child; moving joints (revolute, continuous, prismatic) become coordinates in the order
/// the document declares them; zeros and unit axis components stay literal, every other
/// number becomes a named parameter with its unit. Inertias are rotated from the
/// <inertial><origin> frame into the link frame (numerically, so the I.. parameters are
/// the rotated entries); limits are data; <dynamics> damping becomes joint damping and
/// friction Coulomb friction smoothed over urdf_coulomb_smoothing, each with a warning.
UrdfImport import_urdf_file(const std::string& path, const std::string& name = "");

/// Same, from text already in memory; `display_path` names it in messages.
UrdfImport import_urdf_text(const std::string& text, const std::string& display_path, const std::string& name = "");

/// True if `path` names a URDF file (by its extension, case-insensitive).
bool is_urdf_path(const std::string& path);

/// `name` made a C++ identifier: every run of characters other than letters, digits and _
/// becomes one _, leading and trailing _ are dropped, a leading digit gets `prefix`, a
/// reserved word gets a trailing _ ("/j1" → "j1", "arm-link 2" → "arm_link_2").
std::string urdf_identifier(const std::string& name, const std::string& prefix);

}  // namespace derive
