// Writing output files whole or not at all.
#pragma once

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace derive {

/// One output file, produced in memory before anything touches the disk.
struct OutputFile {
    std::string path;
    std::string content;
};

/// Raised when an output cannot be written; existing files are then left as they were.
class OutputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// Writes every file or none (derive_runtime::write_files_atomically: temporaries renamed into
/// place, symbolic links followed, character devices and FIFOs written through).
void write_files_atomically(const std::vector<OutputFile>& files);

/// Test hook: when set, fails a write after this many bytes in total (negative: off).
void inject_write_failure_after(long bytes);

}  // namespace derive
