// One name splitter and one Greek table for the TeX and MathML printers and the reports.
#include "symbolic/notation.hpp"

#include <algorithm>
#include <cctype>
#include <iterator>

namespace derive {
namespace {

const GreekLetter greek_letters[] = {
    {"alpha", "α", false},   {"beta", "β", false},  {"gamma", "γ", false},  {"delta", "δ", false},   {"epsilon", "ε", false},
    {"zeta", "ζ", false},    {"eta", "η", false},   {"theta", "θ", false},  {"iota", "ι", false},    {"kappa", "κ", false},
    {"lambda", "λ", false},  {"mu", "μ", false},    {"nu", "ν", false},     {"xi", "ξ", false},      {"pi", "π", false},
    {"rho", "ρ", false},     {"sigma", "σ", false}, {"tau", "τ", false},    {"upsilon", "υ", false}, {"phi", "φ", false},
    {"chi", "χ", false},     {"psi", "ψ", false},   {"omega", "ω", false},  {"Gamma", "Γ", true},    {"Delta", "Δ", true},
    {"Theta", "Θ", true},    {"Lambda", "Λ", true}, {"Xi", "Ξ", true},      {"Pi", "Π", true},       {"Sigma", "Σ", true},
    {"Upsilon", "Υ", true},  {"Phi", "Φ", true},    {"Psi", "Ψ", true},     {"Omega", "Ω", true}};

bool all_digits(const std::string& s) {
    return std::all_of(s.begin(), s.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
}

}  // namespace

NameParts split_name(const std::string& name) {
    if (auto u = name.find('_'); u != std::string::npos && u > 0 && u + 1 < name.size()) return {name.substr(0, u), name.substr(u + 1)};
    std::size_t k = name.size();
    while (k > 1 && std::isdigit(static_cast<unsigned char>(name[k - 1]))) --k;
    return {name.substr(0, k), name.substr(k)};
}

const GreekLetter* greek_letter(const std::string& word) {
    auto it = std::find_if(std::begin(greek_letters), std::end(greek_letters), [&](const GreekLetter& g) { return word == g.name; });
    return it == std::end(greek_letters) ? nullptr : &*it;
}

std::string tex_symbol(const std::string& name, int dots) {
    NameParts parts = split_name(name);
    std::string tex = greek_letter(parts.base) ? "\\" + parts.base : latex_text(parts.base);
    if (dots == 1) tex = "\\dot{" + tex + "}";
    if (dots == 2) tex = "\\ddot{" + tex + "}";
    const std::string& sub = parts.subscript;
    if (!sub.empty()) tex += "_{" + (all_digits(sub) ? sub : greek_letter(sub) ? "\\" + sub : "\\mathrm{" + latex_text(sub) + "}") + "}";
    return tex;
}

std::string mathml_symbol(const std::string& name, const std::string& accent) {
    NameParts parts = split_name(name);
    // MathML has spelled capital Greek names out (<mi>Omega</mi>) while TeX prints \Omega;
    // kept so, that no report changes a byte.
    const GreekLetter* greek = greek_letter(parts.base);
    std::string mi = greek && !greek->capital ? "<mi>" + std::string(greek->letter) + "</mi>"
                     : parts.base.size() > 1  ? "<mi mathvariant=\"normal\">" + html_text(parts.base) + "</mi>"
                                              : "<mi>" + html_text(parts.base) + "</mi>";
    if (!accent.empty()) mi = "<mover accent=\"true\">" + mi + "<mo>" + accent + "</mo></mover>";
    const std::string& sub = parts.subscript;
    if (sub.empty()) return mi;
    return "<msub>" + mi + (all_digits(sub) ? "<mn>" + sub + "</mn>" : "<mi>" + html_text(sub) + "</mi>") + "</msub>";
}

std::string html_text(const std::string& text) {
    std::string out;
    for (char c : text) {
        switch (c) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            default: out += c;
        }
    }
    return out;
}

std::string latex_text(const std::string& text) {
    std::string out;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const auto c = static_cast<unsigned char>(text[i]);
        switch (c) {
            case '\\': out += "\\textbackslash{}"; break;
            case '{': case '}': case '_': case '#': case '$': case '%': case '&': out += std::string("\\") + char(c); break;
            case '^': out += "\\textasciicircum{}"; break;
            case '~': out += "\\textasciitilde{}"; break;
            case '<': out += "\\textless{}"; break;
            case '>': out += "\\textgreater{}"; break;
            case '|': out += "\\textbar{}"; break;
            default:
                if (c < 0x80) {
                    out += char(c);
                } else {
                    // UTF-8: Latin-1 letters are inputenc's; Greek goes to math; anything
                    // else pdflatex has no glyph for becomes '?' rather than a failed build.
                    std::size_t len = c >= 0xF0 ? 4 : c >= 0xE0 ? 3 : c >= 0xC0 ? 2 : 1;
                    std::string ch = text.substr(i, len);
                    unsigned cp = len == 2 ? ((c & 0x1Fu) << 6) | (static_cast<unsigned char>(text[i + 1]) & 0x3Fu) : 0;
                    auto small = std::find_if(std::begin(greek_letters), std::end(greek_letters),
                                              [&](const GreekLetter& g) { return !g.capital && ch == g.letter; });
                    if (len == 2 && cp >= 0xA0 && cp <= 0xFF && cp != 0xD7 && cp != 0xF7)
                        out += ch;
                    else if (len == 2 && cp == 0xD7)
                        out += "\\ensuremath{\\times}";
                    else if (len == 2 && cp == 0x3BF)  // omicron is o (\\o is the letter ø)
                        out += "o";
                    else if (len == 2 && cp == 0x3C2)  // final sigma, which has no name of its own in the table
                        out += "\\ensuremath{\\varsigma}";
                    else if (small != std::end(greek_letters))
                        out += std::string("\\ensuremath{\\") + small->name + "}";
                    else
                        out += "?";
                    i += len - 1;
                }
        }
    }
    return out;
}

}  // namespace derive
