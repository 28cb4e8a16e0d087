// Formatting of input-file positions, errors and warnings.
#include "base/diagnostics.hpp"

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

std::string Diagnostic::str() const {
    return pos.str() + (severity == Severity::warning ? ": warning: " : ": note: ") + message;
}

OptionError::OptionError(const std::string& option, const std::string& what)
    : std::runtime_error(option + ": error: " + what), option_(option) {}

}  // namespace derive
