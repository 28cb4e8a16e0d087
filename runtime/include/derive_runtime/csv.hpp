// CSV output of trajectories, written whole or not at all.
#pragma once

#include <string>

#include "derive_runtime/model.hpp"
#include "derive_runtime/simulate.hpp"

namespace derive_runtime {

/// The CSV text: header t,<q...>,d<q...>,<u...> (angles unwrapped, as integrated), one row per
/// sample; times in their shortest exact form (0.03), states and inputs with 17 significant digits.
std::string trajectory_csv(const ModelInfo& info, const Trajectory& trajectory);

/// The shortest decimal text that reads back as exactly t.
std::string format_time(double t);

/// Writes `text` to `path` through a temporary file `path.tmp-<pid>` in the same folder and a
/// rename, so the target is never half-written. Temporaries of `path` left by processes that no
/// longer exist (killed mid-write) are removed first. Throws std::runtime_error naming the file.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace derive_runtime
