// Typed access to a parsed TOML document, every error with file:line:column.
#pragma once

#include <toml++/toml.h>

#include <cstddef>
#include <functional>
#include <initializer_list>
#include <string>

#include "base/diagnostics.hpp"

namespace derive::toml_access {

/// Parses TOML text; rejects empty input, NUL bytes and invalid UTF-8 with their position.
/// `kind` ("model", "paper") words the messages.
toml::table parse(const std::string& text, const std::string& file, const std::string& kind);

std::string type_name(const toml::node& node);

/// The place in the file of byte `offset` of a string's decoded value.
using StringPositions = std::function<SourcePos(std::size_t offset)>;

class Document {
public:
    /// `source`, the text `root` was parsed from, maps places inside strings to the file's
    /// lines and columns (string_positions); without it they count from the opening quote.
    Document(const toml::table& root, std::string file, const std::string* source = nullptr)
        : root_(root), file_(std::move(file)), source_(source) {}

    const toml::table& root() const { return root_; }
    const std::string& file() const { return file_; }

    SourcePos pos_of(const toml::node& node) const;
    /// Position of `key` in `t` (of its value), or of the table if the key is absent.
    SourcePos pos_of(const toml::table& t, const std::string& key) const;

    /// Where each byte of a string's decoded value came from: across the lines of a
    /// """multi-line""" string, and past escapes (\u0031 is one byte from six characters).
    StringPositions string_positions(const toml::node& node) const;

    /// Rejects keys not in `allowed`: a misspelt key is an error, not silently ignored.
    void allow_only(const toml::table& t, std::initializer_list<const char*> allowed) const;

    const toml::table& as_table(const toml::node& node, const std::string& what) const;
    std::string required_string(const toml::table& t, const std::string& key, const std::string& what) const;
    std::string optional_string(const toml::table& t, const std::string& key, const std::string& fallback = "") const;
    double required_number(const toml::table& t, const std::string& key, const std::string& what) const;
    double finite_number(const toml::node& node, const std::string& what) const;
    const toml::array& required_array(const toml::table& t, const std::string& key, const std::string& what) const;
    const toml::array* optional_array(const toml::table& t, const std::string& key, const std::string& what) const;
    const toml::table& required_table(const toml::table& t, const std::string& key, const std::string& what) const;
    const toml::table* optional_table(const toml::table& t, const std::string& key, const std::string& what) const;

private:
    const toml::table& root_;
    std::string file_;
    const std::string* source_;
};

}  // namespace derive::toml_access
