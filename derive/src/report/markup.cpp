// Layout pieces the reports share; the expressions themselves are the printers' (symbolic/).
#include "report/markup.hpp"

#include <cctype>
#include <map>
#include <utility>

namespace derive {
namespace {

const char* const html_style = R"(<style>
body { font-family: sans-serif; max-width: 72rem; margin: 2rem auto; padding: 0 1rem; color: #222; line-height: 1.4; }
h1 { font-size: 1.6rem; } h2 { font-size: 1.25rem; margin-top: 2rem; border-bottom: 1px solid #ccc; }
math[display="block"] { margin: 0.5rem 0 1rem 1rem; overflow-x: auto; overflow-y: hidden; font-size: 1.1rem; }
.side math[display="block"] { text-align: left; }
table { border-collapse: collapse; margin: 1rem 0; } th, td { border: 1px solid #bbb; padding: 0.3rem 0.6rem; text-align: left; vertical-align: top; }
th { background: #eee; } td.match, td.passed { color: #156d1c; } td.equivalent { color: #8a5a00; } td.differs, td.failed { color: #b00020; font-weight: bold; }
.side { display: grid; grid-template-columns: 1fr 1fr; gap: 1rem; } .side > div { border: 1px solid #ddd; padding: 0.5rem; overflow-x: auto; }
.only-paper { background: #ffd6d6; } .only-derived { background: #d3f5d3; }
code { background: #f4f4f4; padding: 0 0.2rem; } .note { color: #555; }
</style>)";

}  // namespace

std::string html_page(const std::string& title, const std::string& body) {
    return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + html_text(title) + "</title>\n" + html_style +
           "\n</head>\n<body>\n" + body + "</body>\n</html>\n";
}

std::string math_block(const std::string& mathml) { return "<math display=\"block\">" + mathml + "</math>\n"; }

PrintStyle latex_style(const Model& model) {
    std::map<std::string, std::string> names;
    for (const auto& c : model.coordinates) {
        names[c.dq.get_name()] = tex_symbol(c.name, 1);
        names[c.ddq.get_name()] = tex_symbol(c.name, 2);
    }
    PrintStyle style;
    style.syntax = Syntax::latex;
    style.symbol_name = [names](const GiNaC::symbol& s) {
        auto it = names.find(s.get_name());
        return it != names.end() ? it->second : tex_symbol(s.get_name(), 0);
    };
    return style;
}

MathMLPrinter mathml_printer(const Model& model) {
    std::map<std::string, std::string> names;
    for (const auto& c : model.coordinates) {
        names[c.q.get_name()] = mathml_symbol(c.name);
        names[c.dq.get_name()] = mathml_symbol(c.name, "&#x2D9;");
        names[c.ddq.get_name()] = mathml_symbol(c.name, "&#xA8;");
    }
    return MathMLPrinter(std::move(names));
}

std::string latex_unit(const std::string& unit) {
    // kg*m^2 -> \ensuremath{\mathrm{kg}\,\mathrm{m}^{2}}; m/s^2 -> \mathrm{m}/\mathrm{s}^{2}.
    std::string out;
    for (std::size_t i = 0; i < unit.size();) {
        char c = unit[i];
        if (std::isalpha(static_cast<unsigned char>(c))) {
            std::size_t j = i;
            while (j < unit.size() && std::isalpha(static_cast<unsigned char>(unit[j]))) ++j;
            out += "\\mathrm{" + unit.substr(i, j - i) + "}";
            i = j;
        } else if (c == '^') {
            std::size_t j = i + 1;
            if (j < unit.size() && unit[j] == '-') ++j;
            while (j < unit.size() && std::isdigit(static_cast<unsigned char>(unit[j]))) ++j;
            if (j == i + 1) return latex_text(unit);  // not an exponent we know: print it as text
            out += "^{" + unit.substr(i + 1, j - i - 1) + "}";
            i = j;
        } else if (c == '*' || c == ' ') {
            out += "\\,";
            ++i;
        } else if (c == '/' || c == '(' || c == ')' || std::isdigit(static_cast<unsigned char>(c)) || c == '-' || c == '.') {
            out += c;
            ++i;
        } else {
            return latex_text(unit);
        }
    }
    return out.empty() ? out : "\\ensuremath{" + out + "}";
}

}  // namespace derive
