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

/// Writes `text` to `path` whole or not at all (write_files_atomically in atomic_file.hpp: a
/// temporary `path.tmp-<pid>` renamed into place, stale temporaries of dead processes removed,
/// symbolic links followed, devices and FIFOs written through). Throws std::runtime_error
/// naming the file.
void write_file_atomically(const std::string& path, const std::string& text);

}  // namespace derive_runtime
