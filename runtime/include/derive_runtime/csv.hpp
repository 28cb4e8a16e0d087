// CSV output of trajectories, written whole or not at all.
#pragma once

#include <string>

#include "derive_runtime/model.hpp"
#include "derive_runtime/simulate.hpp"

namespace derive_runtime {

/// The CSV text: header t,<q...>,d<q...>,<u...> (angles unwrapped, as integrated), one row per
/// sample, 17 significant digits.
std::string trajectory_csv(const ModelInfo& info, const Trajectory& trajectory);

/// Writes `text` to `path` through a temporary file in the same folder and a rename, so the
/// target is never half-written. Throws std::runtime_error naming the file.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace derive_runtime
