// The XML scan: a small reader that keeps what TinyXML (behind urdfdom) drops — the order of
// elements across kinds, and the line and column of every element and attribute.
#include "io/xml_scan.hpp"

#include <cctype>
#include <charconv>
#include <map>

namespace derive {
namespace {

class XmlScanner {
public:
    XmlScanner(const std::string& text, std::string file) : s_(text), file_(std::move(file)) {}

    XmlElement document_element() {
        std::vector<XmlElement> stack;
        XmlElement root;
        bool have_root = false;
        if (starts("\xEF\xBB\xBF")) i_ = 3;  // a UTF-8 byte order mark (CAD exporters write one)
        while (i_ < s_.size()) {
            if (s_[i_] != '<') {
                if (stack.empty() && !std::isspace(static_cast<unsigned char>(s_[i_])))
                    fail("text outside the document element");
                advance();
                continue;
            }
            if (starts("<!--")) {
                skip_past("-->", "comment");
            } else if (starts("<![CDATA[")) {
                if (stack.empty()) fail("CDATA outside the document element");
                skip_past("]]>", "CDATA section");
            } else if (starts("<?")) {
                skip_past("?>", "processing instruction");
            } else if (starts("<!")) {
                skip_declaration();
            } else if (starts("</")) {
                int line = line_, column = column_;
                advance(2);
                std::string name = read_name();
                skip_space();
                if (peek() != '>') fail("expected '>' to close </" + name);
                advance();
                if (stack.empty()) fail_at(line, column, "closing tag </" + name + "> without an opening tag");
                if (stack.back().name != name)
                    fail_at(line, column, "closing tag </" + name + "> does not match <" + stack.back().name + "> (line " +
                                              std::to_string(stack.back().line) + ")");
                XmlElement done = std::move(stack.back());
                stack.pop_back();
                if (stack.empty()) {
                    root = std::move(done);
                    have_root = true;
                } else {
                    stack.back().children.push_back(std::move(done));
                }
            } else {
                if (stack.empty() && have_root) fail("a second document element: an XML file has one");
                XmlElement e = open_tag();
                if (!self_closed_) stack.push_back(std::move(e));
            }
            if (self_closed_) {
                self_closed_ = false;
                if (stack.empty()) {
                    root = std::move(pending_);
                    have_root = true;
                } else {
                    stack.back().children.push_back(std::move(pending_));
                }
            }
        }
        if (!stack.empty())
            fail_at(stack.back().line, stack.back().column, "element <" + stack.back().name + "> is never closed");
        if (!have_root) fail_at(1, 1, "no XML element: not a URDF file");
        return root;
    }

private:
    char peek(std::size_t k = 0) const { return i_ + k < s_.size() ? s_[i_ + k] : '\0'; }
    bool starts(const char* t) const { return s_.compare(i_, std::char_traits<char>::length(t), t) == 0; }
    void advance(std::size_t n = 1) {
        for (; n > 0 && i_ < s_.size(); --n, ++i_) {
            if (s_[i_] == '\n') {
                ++line_;
                column_ = 1;
            } else if ((static_cast<unsigned char>(s_[i_]) & 0xC0) != 0x80) {
                ++column_;  // columns count characters, not UTF-8 continuation bytes
            }
        }
    }
    void skip_space() {
        while (std::isspace(static_cast<unsigned char>(peek()))) advance();
    }
    [[noreturn]] void fail(const std::string& what) const { fail_at(line_, column_, what); }
    [[noreturn]] void fail_at(int line, int column, const std::string& what) const {
        throw InputError({file_, line, column}, "malformed XML: " + printable(what));
    }
    void skip_past(const char* end, const char* what) {
        int line = line_, column = column_;
        std::size_t at = s_.find(end, i_);
        if (at == std::string::npos) fail_at(line, column, std::string(what) + " is never closed");
        advance(at + std::char_traits<char>::length(end) - i_);
    }
    void skip_declaration() {  // <!DOCTYPE ...> with an optional [internal subset]
        int line = line_, column = column_;
        int depth = 0;
        char quote = 0;
        while (i_ < s_.size()) {
            char c = s_[i_];
            if (quote) {
                if (c == quote) quote = 0;
            } else if (c == '"' || c == '\'') {
                quote = c;
            } else if (c == '[') {
                ++depth;
            } else if (c == ']') {
                --depth;
            } else if (c == '>' && depth <= 0) {
                advance();
                return;
            }
            advance();
        }
        fail_at(line, column, "declaration <!...> is never closed");
    }
    static bool name_char(char c) {
        return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == ':' || c == '-' || c == '.' ||
               (static_cast<unsigned char>(c) & 0x80);
    }
    std::string read_name() {
        std::size_t start = i_;
        char c = peek();
        if (!(std::isalpha(static_cast<unsigned char>(c)) || c == '_' || c == ':' || (static_cast<unsigned char>(c) & 0x80)))
            fail(c ? std::string("expected a name, found '") + c + "'" : "unexpected end of file");
        while (name_char(peek())) advance();
        return s_.substr(start, i_ - start);
    }
    std::string decode(const std::string& raw, int line, int column) const {
        std::string out;
        for (std::size_t k = 0; k < raw.size(); ++k) {
            if (raw[k] != '&') {
                out += raw[k];
                continue;
            }
            std::size_t semi = raw.find(';', k);
            if (semi == std::string::npos) fail_at(line, column, "'&' without ';' in an attribute value");
            std::string entity = raw.substr(k + 1, semi - k - 1);
            static const std::map<std::string, std::string> named = {
                {"amp", "&"}, {"lt", "<"}, {"gt", ">"}, {"quot", "\""}, {"apos", "'"}};
            if (auto it = named.find(entity); it != named.end()) {
                out += it->second;
            } else if (entity.size() > 1 && entity[0] == '#') {
                bool hex = entity[1] == 'x';
                unsigned long code = 0;
                const char* first = entity.data() + (hex ? 2 : 1);
                auto [p, ec] = std::from_chars(first, entity.data() + entity.size(), code, hex ? 16 : 10);
                if (ec != std::errc() || p != entity.data() + entity.size() || code == 0 || code > 0x10FFFF)
                    fail_at(line, column, "bad character reference &" + entity + ";");
                append_utf8(out, code);
            } else {
                fail_at(line, column, "unknown entity &" + entity + ";");
            }
            k = semi;
        }
        return out;
    }
    static void append_utf8(std::string& out, unsigned long c) {
        if (c < 0x80) {
            out += static_cast<char>(c);
        } else if (c < 0x800) {
            out += static_cast<char>(0xC0 | (c >> 6));
            out += static_cast<char>(0x80 | (c & 0x3F));
        } else if (c < 0x10000) {
            out += static_cast<char>(0xE0 | (c >> 12));
            out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (c & 0x3F));
        } else {
            out += static_cast<char>(0xF0 | (c >> 18));
            out += static_cast<char>(0x80 | ((c >> 12) & 0x3F));
            out += static_cast<char>(0x80 | ((c >> 6) & 0x3F));
            out += static_cast<char>(0x80 | (c & 0x3F));
        }
    }
    /// Reads <name attr="v" ...> or <name .../>. A self-closing element is left in pending_
    /// (and an empty element returned), an open one is returned for the stack.
    XmlElement open_tag() {
        XmlElement e;
        e.line = line_;
        e.column = column_;
        advance();  // '<'
        e.name = read_name();
        for (;;) {
            bool spaced = std::isspace(static_cast<unsigned char>(peek()));
            skip_space();
            char c = peek();
            if (c == '>') {
                advance();
                return e;
            }
            if (c == '/') {
                advance();
                if (peek() != '>') fail("expected '>' after '/' in <" + e.name);
                advance();
                pending_ = std::move(e);
                self_closed_ = true;
                return {};
            }
            if (c == '\0') fail_at(e.line, e.column, "tag <" + e.name + " is never closed");
            if (!spaced) fail(std::string("expected a space, '>' or '/>' in <") + e.name + ", found '" + c + "'");
            int line = line_, column = column_;
            std::string key = read_name();
            skip_space();
            if (peek() != '=') fail("attribute '" + key + "' of <" + e.name + "> needs '=' and a quoted value");
            advance();
            skip_space();
            char quote = peek();
            if (quote != '"' && quote != '\'') fail("the value of attribute '" + key + "' must be quoted");
            advance();
            std::size_t end = s_.find(quote, i_);
            if (end == std::string::npos) fail_at(line, column, "the value of attribute '" + key + "' is never closed");
            std::string raw = s_.substr(i_, end - i_);
            if (raw.find('<') != std::string::npos) fail_at(line, column, "'<' in the value of attribute '" + key + "'");
            advance(end + 1 - i_);
            for (const auto& [k, v] : e.attributes)
                if (k == key) fail_at(line, column, "attribute '" + key + "' given twice in <" + e.name + ">");
            e.attributes.emplace_back(key, decode(raw, line, column));
            e.attribute_positions.emplace_back(line, column);
        }
    }

    const std::string& s_;
    std::string file_;
    std::size_t i_ = 0;
    int line_ = 1, column_ = 1;
    XmlElement pending_;
    bool self_closed_ = false;
};

}  // namespace

std::string printable(const std::string& s) {
    std::string out;
    for (unsigned char c : s) out += (c < 0x20 || c == 0x7F) ? '?' : static_cast<char>(c);
    return out;
}

XmlElement scan_xml(const std::string& text, const std::string& file) { return XmlScanner(text, file).document_element(); }

}  // namespace derive
