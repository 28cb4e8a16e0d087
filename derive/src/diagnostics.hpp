// Errors that point into an input file: "file:line:column: error: what".
#pragma once

#include <stdexcept>
#include <string>

namespace derive {

/// A place in an input file; line and column count from 1 (0 means unknown).
struct SourcePos {
    std::string file;
    int line = 0;
    int column = 0;

    std::string str() const;
    SourcePos shifted(int columns) const { return {file, line, column + columns}; }
};

/// Raised for anything wrong with an input: the message names the place.
class InputError : public std::runtime_error {
public:
    InputError(const SourcePos& pos, const std::string& what);
    const SourcePos& pos() const { return pos_; }
    const std::string& reason() const { return reason_; }

private:
    SourcePos pos_;
    std::string reason_;
};

}  // namespace derive
