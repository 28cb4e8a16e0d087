// Errors and warnings that point into an input file ("file:line:column: error: what"), and
// errors in command-line options.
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

/// A problem that does not stop the work (a URDF value that was adapted, a coordinate where
/// M loses rank): returned by importers and checks as data; only the command line prints it.
struct Diagnostic {
    enum class Severity { warning, note };
    SourcePos pos;
    Severity severity = Severity::warning;
    std::string message;

    /// "file:line:column: warning: message", as compilers print it.
    std::string str() const;
};

/// Raised for a command-line option whose value cannot be used: "--option: error: what".
class OptionError : public std::runtime_error {
public:
    OptionError(const std::string& option, const std::string& what);
    const std::string& option() const { return option_; }

private:
    std::string option_;
};

}  // namespace derive
