// The `derive equations` report. GiNaC prints the LaTeX; this file only lays it out.
#include "report/report.hpp"

#include <algorithm>
#include <cctype>
#include <cstdint>
#include <map>
#include <sstream>

#include "checks/expression_diff.hpp"
#include "symbolic/printer.hpp"
#include "base/version.hpp"


namespace derive {

using GiNaC::ex;
using GiNaC::matrix;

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

namespace {

using GiNaC::is_a;
using GiNaC::numeric;

const char* const greek_names[] = {"alpha", "beta",  "gamma", "delta", "epsilon", "zeta", "eta",   "theta",
                                   "iota",  "kappa", "lambda", "mu",   "nu",      "xi",   "pi",    "rho",
                                   "sigma", "tau",   "upsilon", "phi", "chi",     "psi",  "omega"};
const char* const greek_letters[] = {"α", "β", "γ", "δ", "ε", "ζ", "η", "θ", "ι", "κ", "λ", "μ",
                                     "ν", "ξ", "π", "ρ", "σ", "τ", "υ", "φ", "χ", "ψ", "ω"};

/// A name as MathML: theta1 -> θ with subscript 1, I_o -> I with subscript o; `accent` (a dot,
/// two dots) goes over the letter, under the subscript, as θ̇₁ is written.
std::string mml_name(const std::string& name, const std::string& accent = "") {
    std::string base = name, sub;
    if (auto u = name.find('_'); u != std::string::npos && u > 0 && u + 1 < name.size()) {
        base = name.substr(0, u);
        sub = name.substr(u + 1);
    } else {
        std::size_t k = name.size();
        while (k > 1 && std::isdigit(static_cast<unsigned char>(name[k - 1]))) --k;
        base = name.substr(0, k);
        sub = name.substr(k);
    }
    std::string letter = html_text(base);
    for (std::size_t i = 0; i < sizeof greek_names / sizeof *greek_names; ++i)
        if (base == greek_names[i]) letter = greek_letters[i];
    std::string mi = base.size() > 1 && letter == html_text(base) ? "<mi mathvariant=\"normal\">" + letter + "</mi>" : "<mi>" + letter + "</mi>";
    if (!accent.empty()) mi = "<mover accent=\"true\">" + mi + "<mo>" + accent + "</mo></mover>";
    if (sub.empty()) return mi;
    bool digits = std::all_of(sub.begin(), sub.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
    return "<msub>" + mi + (digits ? "<mn>" + sub + "</mn>" : "<mi>" + html_text(sub) + "</mi>") + "</msub>";
}

/// MathML of GiNaC expressions, operands in the reproducible order of the text printers, the
/// symbols of q̇ and q̈ with dots, and chosen terms marked (the differing ones of a check).
class MathML {
public:
    explicit MathML(const Model& model) {
        for (const auto& c : model.coordinates) {
            names_[c.q.get_name()] = mml_name(c.name);
            names_[c.dq.get_name()] = mml_name(c.name, "&#x2D9;");
            names_[c.ddq.get_name()] = mml_name(c.name, "&#xA8;");
        }
    }

    /// A sum printed term by term; `marked(term)` says which terms get class `mark_class`.
    /// `stacked`: one term a row (side by side, a long sum does not fit a column's width).
    std::string sum(const std::vector<GiNaC::ex>& terms, const std::vector<bool>& marked, const std::string& mark_class,
                    bool stacked = false) const {
        std::vector<std::pair<std::string, std::size_t>> order;
        for (std::size_t i = 0; i < terms.size(); ++i) order.push_back({stable_print(terms[i]), i});
        std::sort(order.begin(), order.end());
        if (order.empty()) return "<mn>0</mn>";
        stacked = stacked && order.size() > 2;
        std::string out = stacked ? "<mtable columnalign=\"left\">" : "<mrow>";
        bool first = true;
        for (const auto& [key, i] : order) {
            GiNaC::ex t = terms[i];
            bool negative = coefficient(t).is_negative();
            std::string body = print(negative ? GiNaC::ex(-t) : t, 1);
            std::string op = negative ? "<mo>−</mo>" : first ? "" : "<mo>+</mo>";
            std::string term = marked[i] ? "<mrow class=\"" + mark_class + "\">" + op + body + "</mrow>" : op + body;
            out += stacked ? "<mtr><mtd><mrow>" + term + "</mrow></mtd></mtr>" : term;
            first = false;
        }
        return out + (stacked ? "</mtable>" : "</mrow>");
    }

    std::string expression(const GiNaC::ex& e) const { return print(e, 0); }

    std::string matrix(const GiNaC::matrix& m, bool stacked = false) const {
        std::vector<std::vector<std::string>> cells(m.rows());
        for (unsigned i = 0; i < m.rows(); ++i)
            for (unsigned j = 0; j < m.cols(); ++j) {
                std::vector<GiNaC::ex> terms = terms_of(m(i, j));
                cells[i].push_back(stacked ? sum(terms, std::vector<bool>(terms.size(), false), "", true) : expression(m(i, j)));
            }
        return table(cells);
    }

    /// A matrix of MathML cells in brackets; a 1×1 one is its entry.
    static std::string table(const std::vector<std::vector<std::string>>& cells) {
        if (cells.size() == 1 && cells[0].size() == 1) return cells[0][0];
        std::string out = "<mrow><mo>[</mo><mtable>";
        for (const auto& row : cells) {
            out += "<mtr>";
            for (const auto& c : row) out += "<mtd>" + c + "</mtd>";
            out += "</mtr>";
        }
        return out + "</mtable><mo>]</mo></mrow>";
    }

private:
    static numeric coefficient(const GiNaC::ex& t) {
        if (is_a<numeric>(t)) return GiNaC::ex_to<numeric>(t);
        if (is_a<GiNaC::mul>(t))
            for (std::size_t i = 0; i < t.nops(); ++i)
                if (is_a<numeric>(t.op(i))) return GiNaC::ex_to<numeric>(t.op(i));
        return 1;
    }

    static std::string paren(const std::string& s) { return "<mrow><mo>(</mo>" + s + "<mo>)</mo></mrow>"; }

    static std::string text_of(const numeric& n) {
        std::ostringstream s;
        s << n;
        return s.str();
    }

    std::string number(const numeric& n) const {
        if (n.is_integer()) return "<mn>" + text_of(n) + "</mn>";
        if (n.is_rational()) return "<mfrac><mn>" + text_of(n.numer()) + "</mn><mn>" + text_of(n.denom()) + "</mn></mfrac>";
        return "<mn>" + double_literal(n.to_double()) + "</mn>";
    }

    // level: 0 anywhere, 1 a term of a sum (no leading sign), 2 a factor, 3 a power's base.
    std::string print(const GiNaC::ex& e, int level) const {
        if (is_a<GiNaC::add>(e)) {
            std::vector<GiNaC::ex> terms(e.begin(), e.end());
            std::string s = sum(terms, std::vector<bool>(terms.size(), false), "");
            return level >= 2 ? paren(s) : s;
        }
        if (is_a<numeric>(e)) {
            numeric n = GiNaC::ex_to<numeric>(e);
            if (n.is_negative()) return level >= 1 ? paren("<mo>−</mo>" + number(-n)) : "<mrow><mo>−</mo>" + number(-n) + "</mrow>";
            return level >= 3 && !n.is_integer() ? paren(number(n)) : number(n);
        }
        if (is_a<GiNaC::mul>(e)) {
            numeric c = 1;
            std::vector<std::pair<std::string, GiNaC::ex>> num, den;
            for (std::size_t i = 0; i < e.nops(); ++i) {
                GiNaC::ex f = e.op(i);
                if (is_a<numeric>(f)) {
                    c *= GiNaC::ex_to<numeric>(f);
                } else if (is_a<GiNaC::power>(f) && is_a<numeric>(f.op(1)) && GiNaC::ex_to<numeric>(f.op(1)).is_negative()) {
                    den.push_back({stable_print(f), GiNaC::pow(f.op(0), -f.op(1))});
                } else {
                    num.push_back({stable_print(f), f});
                }
            }
            auto by_text = [](const auto& a, const auto& b) {
                bool ta = a.first.rfind("sin(", 0) == 0 || a.first.rfind("cos(", 0) == 0;
                bool tb = b.first.rfind("sin(", 0) == 0 || b.first.rfind("cos(", 0) == 0;
                return ta != tb ? tb : a.first < b.first;
            };
            std::sort(num.begin(), num.end(), by_text);
            std::sort(den.begin(), den.end(), by_text);
            bool negative = c.is_negative();
            if (negative) c = -c;
            auto product = [&](const std::vector<std::pair<std::string, GiNaC::ex>>& fs, const numeric& k) {
                std::string out = "<mrow>";
                bool any = false;
                if (k != 1 || fs.empty()) {
                    out += number(k);
                    any = true;
                }
                for (const auto& f : fs) {
                    out += (any ? "<mo>&#x2062;</mo>" : "") + print(f.second, fs.size() + (any ? 1 : 0) > 1 ? 2 : 1);
                    any = true;
                }
                return out + "</mrow>";
            };
            std::string s = den.empty() && c.denom() == 1 ? product(num, c)
                                                           : "<mfrac>" + product(num, c.numer()) + product(den, c.denom()) + "</mfrac>";
            if (negative) s = "<mrow><mo>−</mo>" + s + "</mrow>";
            return (negative && level >= 1) || level >= 3 ? paren(s) : s;
        }
        if (is_a<GiNaC::power>(e)) {
            GiNaC::ex b = e.op(0), x = e.op(1);
            if (x.is_equal(GiNaC::ex(1) / 2)) return "<msqrt>" + print(b, 0) + "</msqrt>";
            if (is_a<numeric>(x) && GiNaC::ex_to<numeric>(x).is_negative())
                return "<mfrac><mn>1</mn>" + print(GiNaC::pow(b, -x), 0) + "</mfrac>";
            std::string s = "<msup>" + print(b, 3) + print(x, 0) + "</msup>";
            return s;
        }
        if (is_a<GiNaC::symbol>(e)) {
            std::string n = GiNaC::ex_to<GiNaC::symbol>(e).get_name();
            auto it = names_.find(n);
            return it != names_.end() ? it->second : mml_name(n);
        }
        if (is_a<GiNaC::function>(e)) {
            std::string args;
            for (std::size_t i = 0; i < e.nops(); ++i) args += (i ? "<mo>,</mo>" : "") + print(e.op(i), 0);
            std::string s = "<mrow><mi>" + html_text(GiNaC::ex_to<GiNaC::function>(e).get_name()) + "</mi><mo>&#x2061;</mo>" +
                            paren(args) + "</mrow>";
            return s;
        }
        if (e.is_equal(GiNaC::Pi)) return "<mi>π</mi>";
        return "<mtext>" + html_text(stable_print(e)) + "</mtext>";
    }

    std::map<std::string, std::string> names_;
};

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

std::string page(const std::string& title, const std::string& body) {
    return "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" + html_text(title) + "</title>\n" + html_style +
           "\n</head>\n<body>\n" + body + "</body>\n</html>\n";
}

std::string block(const std::string& mathml) { return "<math display=\"block\">" + mathml + "</math>\n"; }

}  // namespace


namespace {

/// A symbol's TeX name: theta1 -> \theta_{1}, dtheta1 -> \dot{\theta}_{1}, g_0 -> g_{0},
/// x_cart -> x_{\mathrm{cart}}, m_pole_tip -> m_{\mathrm{pole\_tip}} (one subscript: TeX allows no
/// double ones). Done here rather than with the symbols' own TeX names, which pass names with
/// underscores through unescaped.
std::string tex_symbol(const std::string& name, int dots) {
    static const char* const greek[] = {"alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa", "lambda", "mu",
                                        "nu", "xi", "pi", "rho", "sigma", "tau", "upsilon", "phi", "chi", "psi", "omega", "Gamma", "Delta",
                                        "Theta", "Lambda", "Xi", "Pi", "Sigma", "Upsilon", "Phi", "Psi", "Omega"};
    auto is_greek = [&](const std::string& w) { return std::find(std::begin(greek), std::end(greek), w) != std::end(greek); };
    std::string base = name, sub;
    if (auto u = name.find('_'); u != std::string::npos && u > 0 && u + 1 < name.size()) {
        base = name.substr(0, u);
        sub = name.substr(u + 1);
    } else {
        std::size_t k = name.size();
        while (k > 0 && std::isdigit(static_cast<unsigned char>(name[k - 1]))) --k;
        base = name.substr(0, k);
        sub = name.substr(k);
    }
    std::string tex = is_greek(base) ? "\\" + base : latex_text(base);
    if (dots == 1) tex = "\\dot{" + tex + "}";
    if (dots == 2) tex = "\\ddot{" + tex + "}";
    if (!sub.empty()) {
        bool digits = std::all_of(sub.begin(), sub.end(), [](char c) { return std::isdigit(static_cast<unsigned char>(c)); });
        tex += "_{" + (digits ? sub : is_greek(sub) ? "\\" + sub : "\\mathrm{" + latex_text(sub) + "}") + "}";
    }
    return tex;
}

/// LaTeX printing with the TeX names above; q̇, q̈ with dots over the coordinate's name.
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

std::string latex_of(const ex& e, const PrintStyle& style) { return print_expression(e, style); }

/// A name as an upright subscript in math mode: p_{\mathrm{pendulum\_rod}}.
std::string latex_name(const std::string& name) { return "\\mathrm{" + latex_text(name) + "}"; }

std::string latex_of(const matrix& m, const PrintStyle& style) {
    if (m.rows() == 1 && m.cols() == 1) return latex_of(m(0, 0), style);
    std::string out = "\\begin{bmatrix}";
    for (unsigned i = 0; i < m.rows(); ++i) {
        for (unsigned j = 0; j < m.cols(); ++j) out += (j ? " & " : " ") + latex_of(m(i, j), style);
        out += i + 1 < m.rows() ? " \\\\" : " ";
    }
    return out + "\\end{bmatrix}";
}

struct Entry {
    std::string quantity;  // name in named_quantities, for citations
    std::string title, symbol, tex_symbol;
    matrix value;
    matrix rhs;  // for equations: the right side; 0×0 otherwise
    std::string mml_symbol = {};  // HTML: the symbol as MathML (default: from `symbol`)
    bool as_is = false;           // printed as derived: a common denominator would hide the terms
};

class Writer {
public:
    Writer(const Paper* paper, ReportFormat format, const TrigCanonical& trig, const MathML& mml, const PrintStyle& tex)
        : paper_(paper), format_(format), trig_(trig), mml_(mml), tex_(tex) {}

    void heading(const std::string& title) {
        switch (format_) {
            case ReportFormat::text: out_ << "\n" << title << "\n" << std::string(title.size(), '-') << "\n"; break;
            case ReportFormat::markdown: out_ << "\n## " << title << "\n\n"; break;
            case ReportFormat::latex: out_ << "\\section*{" << latex_text(title) << "}\n"; break;
            case ReportFormat::html: out_ << "<h2>" << html_text(title) << "</h2>\n"; break;
        }
    }

    void entry(const Entry& e) {
        matrix v = e.as_is ? e.value : trig_.simplest(e.value);
        std::string cite = citation(e.quantity);
        switch (format_) {
            case ReportFormat::text:
                out_ << e.symbol << " = " << format_matrix(v);
                if (e.rhs.rows()) out_ << " = " << format_matrix(e.rhs);
                if (!cite.empty()) out_ << "    [paper " << cite << "]";
                out_ << "\n";
                break;
            case ReportFormat::markdown:
                out_ << e.title << (cite.empty() ? "" : " (paper " + cite + ")") << ":\n\n$$" << e.tex_symbol << " = "
                     << latex_of(v, tex_) << (e.rhs.rows() ? " = " + latex_of(e.rhs, tex_) : "") << "$$\n\n";
                break;
            case ReportFormat::latex:
                out_ << latex_text(e.title) << (cite.empty() ? "" : " (paper " + cite + ")") << ":\n\\begin{equation*}\n" << e.tex_symbol
                     << " = " << latex_of(v, tex_) << (e.rhs.rows() ? " = " + latex_of(e.rhs, tex_) : "") << "\n\\end{equation*}\n";
                break;
            case ReportFormat::html:
                out_ << "<p>" << html_text(e.title) << (cite.empty() ? "" : " (paper " + html_text(cite) + ")") << ":</p>\n"
                     << block((e.mml_symbol.empty() ? mml_name(e.symbol) : e.mml_symbol) + "<mo>=</mo>" + mml_.matrix(v) +
                              (e.rhs.rows() ? "<mo>=</mo>" + mml_.matrix(e.rhs) : ""));
                break;
        }
    }

    std::ostringstream& out() { return out_; }

private:
    std::string citation(const std::string& quantity) const {
        if (!paper_) return "";
        std::string numbers;
        for (const auto& eq : paper_->equations)
            if (eq.quantity == quantity) numbers += (numbers.empty() ? "eq. " : ", ") + eq.number;
        return numbers;
    }

    const Paper* paper_;
    ReportFormat format_;
    const TrigCanonical& trig_;
    const MathML& mml_;
    const PrintStyle& tex_;
    std::ostringstream out_;
};

}  // namespace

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
                    static const char* const greek[] = {"alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta",
                                                        "iota", "kappa", "lambda", "mu", "nu", "xi", "o", "pi", "rho",
                                                        "varsigma", "sigma", "tau", "upsilon", "phi", "chi", "psi", "omega"};
                    if (len == 2 && cp >= 0xA0 && cp <= 0xFF && cp != 0xD7 && cp != 0xF7)
                        out += ch;
                    else if (len == 2 && cp == 0xD7)
                        out += "\\ensuremath{\\times}";
                    else if (len == 2 && cp == 0x3BF)  // omicron is o (\\o is the letter ø)
                        out += "o";
                    else if (len == 2 && cp >= 0x3B1 && cp <= 0x3C9)
                        out += std::string("\\ensuremath{\\") + greek[cp - 0x3B1] + "}";
                    else
                        out += "?";
                    i += len - 1;
                }
        }
    }
    return out;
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

std::string equations_report(const Model& model, const Mechanics& mech, const Paper* paper, ReportFormat format) {
    TrigCanonical trig = trig_canonical_for(model);
    MathML mml(model);
    PrintStyle tex = latex_style(model);
    Writer w(paper, format, trig, mml, tex);
    const bool html = format == ReportFormat::html;
    auto scalar = [](const ex& e) { return matrix{{e}}; };
    if (format == ReportFormat::latex)
        w.out() << "\\documentclass{article}\n\\usepackage[utf8]{inputenc}\n\\usepackage{amsmath}\n"
                   "\\usepackage[margin=2cm]{geometry}\n\\begin{document}\n";
    std::string title = "Equations of motion of " + model.name;
    if (format == ReportFormat::text) w.out() << title << "\n" << std::string(title.size(), '=') << "\n";
    if (format == ReportFormat::markdown) w.out() << "# " << title << "\n";
    if (format == ReportFormat::latex) w.out() << "\\section*{" << latex_text(title) << "}\n";
    if (html) w.out() << "<h1>" << html_text(title) << "</h1>\n";
    if (!model.description.empty())
        w.out() << "\n"
                << (format == ReportFormat::latex ? latex_text(model.description)
                    : html                        ? "<p>" + html_text(model.description) + "</p>"
                                                  : model.description)
                << "\n";

    w.heading("Coordinates and parameters");
    std::string q, q_tex;
    for (const auto& c : model.coordinates) {
        q += (q.empty() ? "" : ", ") + c.name;
        q_tex += (q_tex.empty() ? "" : ", ") + latex_of(c.q, tex);
    }
    if (html) {
        std::string q_mml;
        for (const auto& c : model.coordinates) q_mml += (q_mml.empty() ? "" : "<mo>,</mo>") + mml.expression(c.q);
        w.out() << "<p>Coordinates: <math><mi>q</mi><mo>=</mo><mo>(</mo>" << q_mml << "<mo>)</mo></math></p>\n"
                << "<table id=\"parameters\">\n<tr><th>parameter</th><th>value</th><th>unit</th><th>description</th></tr>\n";
        for (const auto& p : model.parameters)
            w.out() << "<tr><td><math>" << mml.expression(p.symbol) << "</math> <code>" << html_text(p.name) << "</code></td><td>"
                    << double_literal(p.value) << "</td><td>" << html_text(p.unit) << "</td><td>" << html_text(p.description)
                    << "</td></tr>\n";
        w.out() << "</table>\n";
    } else {
        w.out() << (format == ReportFormat::latex ? "$q = (" + q_tex + ")$" : "q = (" + q + ")") << "\n";
    }
    for (const auto& p : model.parameters) {
        if (html) break;
        if (format == ReportFormat::markdown) w.out() << "\n- ";
        if (format == ReportFormat::latex) {
            w.out() << "\n\n$" << latex_of(p.symbol, tex) << " = " << p.value << "$~" << latex_unit(p.unit)
                    << (p.description.empty() ? "" : " (" + latex_text(p.description) + ")");
            continue;
        }
        w.out() << p.name << " = " << p.value << " " << p.unit << (p.description.empty() ? "" : "  (" + p.description + ")");
        if (format == ReportFormat::text) w.out() << "\n";
    }
    w.out() << "\n";

    w.heading("Bodies");
    for (std::size_t i = 0; i < model.bodies.size(); ++i) {
        const auto& b = mech.bodies[i];
        if (model.bodies[i].has_mass)
            w.entry({"p_" + b.name, "Centre of mass of " + b.name, "p_" + b.name, "p_{" + latex_name(b.name) + "}",
                     matrix{{b.position[0]}, {b.position[1]}, {b.position[2]}}, matrix(0, 0)});
        w.entry({"K_" + b.name, "Kinetic energy of " + b.name, "K_" + b.name, "K_{" + latex_name(b.name) + "}", scalar(b.K), matrix(0, 0)});
        if (!b.U.is_zero())
            w.entry({"U_" + b.name, "Potential energy of " + b.name, "U_" + b.name, "U_{" + latex_name(b.name) + "}", scalar(b.U), matrix(0, 0)});
    }

    w.heading("Energies and Lagrangian");
    w.entry({"K", "Kinetic energy", "K", "K", scalar(mech.K), matrix(0, 0)});
    w.entry({"U", "Potential energy", "U", "U", scalar(mech.U), matrix(0, 0)});
    w.entry({"L", "Lagrangian", "L", "L", scalar(mech.L), matrix(0, 0)});

    w.heading("Equations of motion (Euler-Lagrange)");
    for (unsigned i = 0; i < model.nq(); ++i) {
        const Coordinate& coord = model.coordinates[i];
        const std::string& c = coord.name;
        w.entry({"eom_" + c, "Equation of " + c, "d/dt dL/dd" + c + " - dL/d" + c,
                 "\\frac{d}{dt}\\frac{\\partial L}{\\partial " + latex_of(coord.dq, tex) + "} - \\frac{\\partial L}{\\partial " +
                     latex_of(coord.q, tex) + "}",
                 scalar(mech.euler_lagrange(i, 0)), scalar(mech.Q(i, 0)),
                 "<mfrac><mi>d</mi><mrow><mi>d</mi><mi>t</mi></mrow></mfrac><mfrac><mrow><mo>∂</mo><mi>L</mi></mrow><mrow><mo>∂</mo>" +
                     mml.expression(coord.dq) + "</mrow></mfrac><mo>−</mo><mfrac><mrow><mo>∂</mo><mi>L</mi></mrow><mrow><mo>∂</mo>" +
                     mml.expression(coord.q) + "</mrow></mfrac>"});
    }

    w.heading("M(q) ddq + C(q, dq) dq + G(q) = Q");
    w.entry({"M", "Mass matrix", "M", "M", mech.M, matrix(0, 0)});
    w.entry({"C", "Coriolis matrix (Christoffel)", "C", "C", mech.C, matrix(0, 0)});
    w.entry({"G", "Gravity vector", "G", "G", mech.G, matrix(0, 0)});
    // Q and its parts, when it is more than unit forces of the inputs, as derived:
    // the simplest form would put Coulomb friction's square root under a common denominator.
    bool mapped = false, dissipative = false;
    for (const Input& u : model.inputs) mapped = mapped || u.mapped;
    for (unsigned i = 0; i < model.nq(); ++i) dissipative = dissipative || !mech.Qd(i, 0).is_zero();
    const bool parts = mapped || dissipative;
    w.entry({"Q", "Generalized forces", "Q", "Q", mech.Q, matrix(0, 0), {}, parts});
    if (mapped)
        w.entry({"Qu", "Generalized forces of the inputs (their maps)", "Q_u", "Q_u", mech.Qu, matrix(0, 0),
                 "<msub><mi>Q</mi><mi>u</mi></msub>", true});
    if (dissipative)
        w.entry({"Qd", "Dissipative forces (viscous damping, Coulomb friction Fc dq/sqrt(dq^2 + eps^2), -dR/ddq)", "Q_d", "Q_d",
                 mech.Qd, matrix(0, 0), "<msub><mi>Q</mi><mi>d</mi></msub>", true});
    if (!model.dissipation.is_zero())
        w.entry({"", "Dissipation function", "R", "R", scalar(GiNaC::expand(model.dissipation)), matrix(0, 0), {}, true});
    if (format == ReportFormat::latex) w.out() << "\\end{document}\n";
    if (html) return page(title, w.out().str() + "<p class=\"note\">Generated by derive " DERIVE_VERSION ".</p>\n");
    return w.out().str();
}

std::string check_report_html(const Model& model, const Paper& paper, const PaperDiff& diff, const std::vector<CheckResult>& checks) {
    TrigCanonical trig = trig_canonical_for(model);
    MathML mml(model);
    std::ostringstream b;
    int counts[3] = {0, 0, 0};
    for (const auto& e : diff.equations) ++counts[static_cast<int>(e.status)];
    std::string title = "Paper check: " + model.name;
    b << "<h1>" << html_text(title) << "</h1>\n<p>Model <code>" << html_text(diff.model) << "</code> against the transcription <code>"
      << html_text(diff.paper) << "</code>" << (paper.title.empty() ? "" : " of <em>" + html_text(paper.title) + "</em>") << ": <strong>"
      << counts[0] << " match, " << counts[1] << " equivalent, " << counts[2] << " differ</strong>.</p>\n";

    b << "<h2 id=\"status\">Status of every equation</h2>\n<table id=\"status-table\">\n<tr><th>eq.</th><th>quantity</th><th>status</th><th>printed − derived</th></tr>\n";
    for (const auto& e : diff.equations) {
        const char* s = to_string(e.status);
        b << "<tr><td><a href=\"#eq-" << html_text(e.number) << "\">(" << html_text(e.number) << ")</a></td><td><code>" << html_text(e.quantity)
          << "</code></td><td class=\"" << s << "\">" << s << "</td><td>"
          << (e.status == DiffStatus::differs ? "<code>" + html_text(e.terms.difference) + "</code>" : html_text(e.detail)) << "</td></tr>\n";
    }
    for (const auto& n : diff.not_checked)
        b << "<tr><td>(" << html_text(n.number) << ")</td><td></td><td>not checked</td><td>" << html_text(n.reason) << "</td></tr>\n";
    b << "</table>\n";

    b << "<h2>The paper's equations and the derived ones, side by side</h2>\n<p class=\"note\">Terms found on one side only are "
         "highlighted: <span class=\"only-paper\">only in the paper</span>, <span class=\"only-derived\">only in the derivation</span> "
         "(both sides expanded in the same canonical trigonometric form).</p>\n";
    for (const EquationDiff& e : diff.equations) {
        auto found = std::find_if(paper.equations.begin(), paper.equations.end(),
                                  [&](const PaperEquation& p) { return p.number == e.number && p.quantity == e.quantity; });
        if (found == paper.equations.end()) continue;
        const PaperEquation& pe = *found;
        b << "<h3 id=\"eq-" << html_text(e.number) << "\">(" << html_text(e.number) << ") <code>" << html_text(e.quantity) << "</code>: "
          << to_string(e.status) << "</h3>\n";
        if (!e.notation_used.empty()) {
            b << "<p class=\"note\">reading";
            for (const auto& n : e.notation_used) b << " " << html_text(n);
            b << "</p>\n";
        }
        if (!e.detail.empty()) b << "<p class=\"note\">" << html_text(e.detail) << "</p>\n";
        std::string paper_side, derived_side;
        const GiNaC::matrix &a = pe.printed, &d = pe.derived;
        bool same_shape = a.rows() == d.rows() && a.cols() == d.cols();
        if (e.status == DiffStatus::differs && same_shape) {
            // Every entry as a sum of canonical terms, the unmatched ones marked, in whichever
            // normal form (cos or sin reduced) leaves fewer unmatched, as the text report does.
            auto side = [&](bool paper_first) {
                std::vector<std::vector<std::string>> cells(a.rows());
                for (unsigned i = 0; i < a.rows(); ++i)
                    for (unsigned j = 0; j < a.cols(); ++j) {
                        std::vector<GiNaC::ex> best_x;
                        std::vector<bool> best_marks;
                        std::size_t best_count = SIZE_MAX;
                        for (bool in_cos : {false, true}) {
                            auto form = [&](const GiNaC::ex& x) { return in_cos ? trig.canonical_in_cos(x) : trig.canonical(x); };
                            std::vector<GiNaC::ex> tx = terms_of(form(paper_first ? a(i, j) : d(i, j)));
                            std::vector<GiNaC::ex> ty = terms_of(form(paper_first ? d(i, j) : a(i, j)));
                            std::vector<bool> marks(tx.size(), true), used(ty.size(), false);
                            std::size_t count = 0;
                            for (std::size_t p = 0; p < tx.size(); ++p) {
                                for (std::size_t r = 0; r < ty.size(); ++r)
                                    if (!used[r] && (tx[p] - ty[r]).is_zero()) {
                                        used[r] = true;
                                        marks[p] = false;
                                        break;
                                    }
                                count += marks[p] ? 1 : 0;
                            }
                            for (bool u : used) count += u ? 0 : 1;
                            if (count < best_count) {
                                best_count = count;
                                best_x = tx;
                                best_marks = marks;
                            }
                        }
                        cells[i].push_back(mml.sum(best_x, best_marks, paper_first ? "only-paper" : "only-derived", true));
                    }
                return mml.table(cells);
            };
            paper_side = side(true);
            derived_side = side(false);
        } else {
            paper_side = mml.matrix(trig.simplest(a), true);
            derived_side = mml.matrix(trig.simplest(d), true);
        }
        b << "<div class=\"side\">\n<div><strong>paper (" << html_text(e.number) << ")</strong>" << block(paper_side)
          << "<p class=\"note\">as printed: <code>" << html_text(pe.printed_text) << "</code></p></div>\n<div><strong>derived</strong>"
          << block(derived_side) << "</div>\n</div>\n";
        if (e.status == DiffStatus::differs) b << "<p>printed − derived = <code>" << html_text(e.terms.difference) << "</code></p>\n";
    }

    b << "<h2 id=\"structure\">Structural checks of the derivation</h2>\n<table id=\"structural-checks\">\n<tr><th>check</th><th>result</th><th>detail</th></tr>\n";
    for (const auto& c : checks)
        b << "<tr><td>" << html_text(c.name) << "</td><td class=\"" << (c.passed ? "passed\">passed" : "failed\">FAILED") << "</td><td>"
          << html_text(c.detail) << "</td></tr>\n";
    b << "</table>\n<p class=\"note\">Generated by derive " << DERIVE_VERSION << ".</p>\n";
    return page(title, b.str());
}

}  // namespace derive
