// A RobotDescription written as a tree-form model file (TOML): what `derive import` saves.
#pragma once

#include <string>

#include "io/robot_description.hpp"

namespace derive {

/// The model file of `robot`: comments on frames and names, the coordinates, the parameters
/// grouped by joint and link, the inputs and the bodies. Reading it (load_model_text) gives the
/// model build_model(robot) gives, apart from positions. Deterministic: no path, time or host.
std::string write_model_file(const RobotDescription& robot);

/// The shortest decimal text that reads back as exactly `v` (a TOML float: "0.0", "1.5", "1e-20").
std::string toml_number(double v);

/// `s` as a TOML basic string, quoted and escaped.
std::string toml_string(const std::string& s);

}  // namespace derive
