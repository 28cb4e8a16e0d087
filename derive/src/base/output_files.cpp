// derive's outputs through the runtime's one writer (derive_runtime/atomic_file.hpp).
#include "base/output_files.hpp"

#include "derive_runtime/atomic_file.hpp"

namespace derive {
namespace {

long failure_budget = -1;

}  // namespace

void inject_write_failure_after(long bytes) { failure_budget = bytes; }

void write_files_atomically(const std::vector<OutputFile>& files) {
    std::vector<derive_runtime::FileText> texts;
    for (const auto& f : files) texts.push_back({f.path, f.content});
    try {
        derive_runtime::write_files_atomically(texts, failure_budget);
    } catch (const derive_runtime::FileWriteError& e) {
        throw OutputError(e.what());
    }
}

}  // namespace derive
