// A positioned XML scan: elements and attributes in document order with their lines and columns.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "base/diagnostics.hpp"

namespace derive {

/// A name as it may appear in a comment, a description or a message: one line, printable
/// (control characters become '?').
std::string printable(const std::string& s);

/// One element: its name, where its '<' is, its attributes in the order written (values
/// decoded) with where each attribute's name is, and its child elements in document order.
struct XmlElement {
    std::string name;
    int line = 0, column = 0;
    std::vector<std::pair<std::string, std::string>> attributes;
    std::vector<std::pair<int, int>> attribute_positions;  // line and column of each attribute
    std::vector<XmlElement> children;

    const std::string* attribute(const std::string& key) const {
        for (const auto& [k, v] : attributes)
            if (k == key) return &v;
        return nullptr;
    }
    /// Where attribute `key` is written; the element's own position when it has none.
    std::pair<int, int> attribute_position(const std::string& key) const {
        for (std::size_t i = 0; i < attributes.size(); ++i)
            if (attributes[i].first == key) return attribute_positions[i];
        return {line, column};
    }
    const XmlElement* child(const std::string& key) const {
        for (const auto& c : children)
            if (c.name == key) return &c;
        return nullptr;
    }
};

/// The document element of `text`. It accepts what XML 1.0 allows in robot files
/// (declarations, comments, CDATA, DOCTYPE, entities) and throws an InputError "malformed
/// XML: ..." at the line and column of the first malformation, naming `file`.
XmlElement scan_xml(const std::string& text, const std::string& file);

}  // namespace derive
