// Formatting of input-file positions and errors.
#include "diagnostics.hpp"

namespace derive {

std::string SourcePos::str() const {
    std::string s = file.empty() ? "<input>" : file;
    if (line > 0) {
        s += ":" + std::to_string(line);
        if (column > 0) s += ":" + std::to_string(column);
    }
    return s;
}

InputError::InputError(const SourcePos& pos, const std::string& what)
    : std::runtime_error(pos.str() + ": error: " + what), pos_(pos), reason_(what) {}

}  // namespace derive
