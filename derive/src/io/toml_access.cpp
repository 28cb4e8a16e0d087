// Implementation of the typed TOML accessors.
#include "io/toml_access.hpp"

#include <cctype>
#include <cmath>

#include "symbolic/expression_text.hpp"

namespace derive::toml_access {
namespace {

// Returns the byte offset of the first invalid UTF-8 sequence, or npos.
std::size_t invalid_utf8_at(const std::string& s) {
    std::size_t i = 0, n = s.size();
    while (i < n) {
        unsigned char c = static_cast<unsigned char>(s[i]);
        std::size_t len = c < 0x80 ? 1 : (c >> 5) == 0x6 ? 2 : (c >> 4) == 0xE ? 3 : (c >> 3) == 0x1E ? 4 : 0;
        if (len == 0 || i + len > n) return i;
        for (std::size_t k = 1; k < len; ++k)
            if ((static_cast<unsigned char>(s[i + k]) >> 6) != 0x2) return i;
        if (len == 2 && c < 0xC2) return i;  // overlong
        i += len;
    }
    return std::string::npos;
}

SourcePos pos_at_offset(const std::string& s, std::size_t offset, const std::string& file) {
    int line = 1, col = 1;
    for (std::size_t i = 0; i < offset && i < s.size(); ++i) {
        if (s[i] == '\n') {
            ++line;
            col = 1;
        } else if ((static_cast<unsigned char>(s[i]) >> 6) != 0x2) {
            ++col;
        }
    }
    return {file, line, col};
}

// Byte offset of (line, column) in `s`, the column counted in code points as toml++ does.
std::size_t offset_of(const std::string& s, int line, int column) {
    std::size_t i = 0;
    for (int l = 1; l < line && i < s.size(); ++i)
        if (s[i] == '\n') ++l;
    for (int c = 1; c < column && i < s.size(); ++c) {
        ++i;
        while (i < s.size() && (static_cast<unsigned char>(s[i]) >> 6) == 0x2) ++i;
    }
    return i;
}

std::size_t utf8_length(unsigned long code_point) {
    return code_point < 0x80 ? 1 : code_point < 0x800 ? 2 : code_point < 0x10000 ? 3 : 4;
}

// Byte offset in `s` of byte `at` of the value of the string literal starting at `open` (its
// first quote), following TOML's rules: escapes in basic strings, none in literal ones, a
// newline right after an opening """ dropped, a line-ending backslash eating the whitespace.
std::size_t source_offset(const std::string& s, std::size_t open, std::size_t at) {
    const std::size_t n = s.size();
    const char quote = s[open];
    const bool multi = s.compare(open, 3, std::string(3, quote)) == 0, literal = quote == '\'';
    std::size_t i = open + (multi ? 3 : 1), decoded = 0;
    if (multi && i < n && s[i] == '\n') ++i;
    else if (multi && i + 1 < n && s[i] == '\r' && s[i + 1] == '\n') i += 2;
    while (i < n && decoded < at) {
        if (multi && s[i] == '\r' && i + 1 < n && s[i + 1] == '\n') {  // CRLF reads as one \n
            i += 2;
            ++decoded;
        } else if (!literal && s[i] == '\\' && i + 1 < n) {
            char e = s[i + 1];
            if (e == 'u' || e == 'U') {
                std::size_t digits = e == 'u' ? 4 : 8;
                decoded += utf8_length(std::stoul(s.substr(i + 2, digits), nullptr, 16));
                i += 2 + digits;
            } else if (multi && (e == ' ' || e == '\t' || e == '\n' || e == '\r')) {
                for (++i; i < n && std::isspace(static_cast<unsigned char>(s[i]));) ++i;
            } else {
                i += 2;
                ++decoded;
            }
        } else {
            ++i;
            ++decoded;
        }
    }
    return i;
}

}  // namespace

toml::table parse(const std::string& text, const std::string& file, const std::string& kind) {
    if (text.find_first_not_of(" \t\r\n") == std::string::npos)
        throw InputError({file, 1, 1}, "empty " + kind + " file");
    if (std::size_t nul = text.find('\0'); nul != std::string::npos)
        throw InputError(pos_at_offset(text, nul, file), "binary data (a NUL byte): not a TOML " + kind + " file");
    if (std::size_t bad = invalid_utf8_at(text); bad != std::string::npos)
        throw InputError(pos_at_offset(text, bad, file), "invalid UTF-8: a TOML " + kind + " file must be UTF-8 text");
    try {
        return toml::parse(text, file);
    } catch (const toml::parse_error& e) {
        const auto& b = e.source().begin;
        throw InputError({file, static_cast<int>(b.line), static_cast<int>(b.column)},
                         "TOML syntax: " + std::string(e.description()));
    }
}

std::string type_name(const toml::node& node) {
    switch (node.type()) {
        case toml::node_type::string: return "a string";
        case toml::node_type::integer: return "an integer";
        case toml::node_type::floating_point: return "a number";
        case toml::node_type::boolean: return "a boolean";
        case toml::node_type::array: return "an array";
        case toml::node_type::table: return "a table";
        default: return "a date or time";
    }
}

SourcePos Document::pos_of(const toml::node& node) const {
    const auto& b = node.source().begin;
    return {file_, static_cast<int>(b.line), static_cast<int>(b.column)};
}

StringPositions Document::string_positions(const toml::node& node) const {
    SourcePos begin = pos_of(node);
    if (!source_ || !node.is_string() || begin.line <= 0)
        return [begin](std::size_t at) { return begin.shifted(1 + static_cast<int>(at)); };
    const std::string* source = source_;
    std::size_t open = offset_of(*source, begin.line, begin.column);
    if (open >= source->size() || ((*source)[open] != '"' && (*source)[open] != '\''))
        return [begin](std::size_t at) { return begin.shifted(1 + static_cast<int>(at)); };
    std::string file = file_;
    return [source, open, file](std::size_t at) { return pos_at_offset(*source, source_offset(*source, open, at), file); };
}

SourcePos Document::pos_of(const toml::table& t, const std::string& key) const {
    if (const toml::node* n = t.get(key)) return pos_of(*n);
    return pos_of(t);
}

void Document::allow_only(const toml::table& t, std::initializer_list<const char*> allowed) const {
    for (const auto& [key, node] : t) {
        bool ok = false;
        for (const char* a : allowed) ok = ok || key.str() == a;
        if (!ok) {
            std::string list;
            for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
            const auto& b = key.source().begin;
            SourcePos pos = b.line ? SourcePos{file_, static_cast<int>(b.line), static_cast<int>(b.column)} : pos_of(node);
            throw InputError(pos, "unknown key '" + std::string(key.str()) + "' (expected one of: " + list + ")");
        }
    }
}

const toml::table& Document::as_table(const toml::node& node, const std::string& what) const {
    const toml::table* t = node.as_table();
    if (!t) throw InputError(pos_of(node), what + " must be a table, not " + type_name(node));
    return *t;
}

std::string Document::required_string(const toml::table& t, const std::string& key, const std::string& what) const {
    const toml::node* n = t.get(key);
    if (!n) throw InputError(pos_of(t), what + " is missing '" + key + "'");
    const auto* s = n->as_string();
    if (!s) throw InputError(pos_of(*n), what + " '" + key + "' must be a string, not " + type_name(*n));
    return s->get();
}

std::string Document::optional_string(const toml::table& t, const std::string& key, const std::string& fallback) const {
    const toml::node* n = t.get(key);
    if (!n) return fallback;
    const auto* s = n->as_string();
    if (!s) throw InputError(pos_of(*n), "'" + key + "' must be a string, not " + type_name(*n));
    return s->get();
}

double Document::finite_number(const toml::node& node, const std::string& what) const {
    double v;
    if (const auto* i = node.as_integer()) {
        v = static_cast<double>(i->get());
    } else if (const auto* f = node.as_floating_point()) {
        v = f->get();
    } else {
        throw InputError(pos_of(node), what + " must be a number, not " + type_name(node));
    }
    if (!std::isfinite(v)) throw InputError(pos_of(node), what + " must be finite, got " + format_number(v));
    return v;
}

double Document::required_number(const toml::table& t, const std::string& key, const std::string& what) const {
    const toml::node* n = t.get(key);
    if (!n) throw InputError(pos_of(t), what + " is missing '" + key + "'");
    return finite_number(*n, what + " '" + key + "'");
}

const toml::array& Document::required_array(const toml::table& t, const std::string& key, const std::string& what) const {
    const toml::array* a = optional_array(t, key, what);
    if (!a) throw InputError(pos_of(t), what + " is missing '" + key + "'");
    return *a;
}

const toml::array* Document::optional_array(const toml::table& t, const std::string& key, const std::string& what) const {
    const toml::node* n = t.get(key);
    if (!n) return nullptr;
    const toml::array* a = n->as_array();
    if (!a) throw InputError(pos_of(*n), what + " '" + key + "' must be an array, not " + type_name(*n));
    return a;
}

const toml::table& Document::required_table(const toml::table& t, const std::string& key, const std::string& what) const {
    const toml::table* r = optional_table(t, key, what);
    if (!r) throw InputError(pos_of(t), what + " is missing '" + key + "'");
    return *r;
}

const toml::table* Document::optional_table(const toml::table& t, const std::string& key, const std::string& what) const {
    const toml::node* n = t.get(key);
    if (!n) return nullptr;
    const toml::table* r = n->as_table();
    if (!r) throw InputError(pos_of(*n), what + " '" + key + "' must be a table, not " + type_name(*n));
    return r;
}

}  // namespace derive::toml_access
