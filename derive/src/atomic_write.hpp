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

/// Writes each file to a temporary file in its target folder, flushes it to disk, then
/// renames all of them into place. On any error every temporary file is removed and no
/// existing output has changed (a rename is atomic; renames happen only after every
/// temporary file was written in full).
void write_files_atomically(const std::vector<OutputFile>& files);

/// Test hook: when set, fails a write after this many bytes in total (negative: off).
void inject_write_failure_after(long bytes);

}  // namespace derive
