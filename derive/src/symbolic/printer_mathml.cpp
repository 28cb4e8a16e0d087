// The MathML printer: one recursive function over sums, products, powers, numbers, symbols and functions.
#include "symbolic/printer_mathml.hpp"

#include <algorithm>
#include <sstream>
#include <utility>

#include "symbolic/notation.hpp"
#include "symbolic/printer.hpp"
#include "symbolic/trig_canonical.hpp"

namespace derive {
namespace {

using GiNaC::is_a;
using GiNaC::numeric;

numeric coefficient(const GiNaC::ex& t) {
    if (is_a<numeric>(t)) return GiNaC::ex_to<numeric>(t);
    if (is_a<GiNaC::mul>(t))
        for (std::size_t i = 0; i < t.nops(); ++i)
            if (is_a<numeric>(t.op(i))) return GiNaC::ex_to<numeric>(t.op(i));
    return 1;
}

std::string paren(const std::string& s) { return "<mrow><mo>(</mo>" + s + "<mo>)</mo></mrow>"; }

std::string text_of(const numeric& n) {
    std::ostringstream s;
    s << n;
    return s.str();
}

std::string number(const numeric& n) {
    if (n.is_integer()) return "<mn>" + text_of(n) + "</mn>";
    if (n.is_rational()) return "<mfrac><mn>" + text_of(n.numer()) + "</mn><mn>" + text_of(n.denom()) + "</mn></mfrac>";
    return "<mn>" + double_literal(n.to_double()) + "</mn>";
}

}  // namespace

MathMLPrinter::MathMLPrinter(std::map<std::string, std::string> names) : names_(std::move(names)) {}

std::string MathMLPrinter::expression(const GiNaC::ex& e) const { return print(e, 0); }

std::string MathMLPrinter::sum(const std::vector<GiNaC::ex>& terms, const std::vector<bool>& marked, const std::string& mark_class,
                               bool stacked) const {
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

std::string MathMLPrinter::matrix(const GiNaC::matrix& m, bool stacked) const {
    std::vector<std::vector<std::string>> cells(m.rows());
    for (unsigned i = 0; i < m.rows(); ++i)
        for (unsigned j = 0; j < m.cols(); ++j) {
            std::vector<GiNaC::ex> terms = terms_of(m(i, j));
            cells[i].push_back(stacked ? sum(terms, std::vector<bool>(terms.size(), false), "", true) : expression(m(i, j)));
        }
    return table(cells);
}

std::string MathMLPrinter::table(const std::vector<std::vector<std::string>>& cells) {
    if (cells.size() == 1 && cells[0].size() == 1) return cells[0][0];
    std::string out = "<mrow><mo>[</mo><mtable>";
    for (const auto& row : cells) {
        out += "<mtr>";
        for (const auto& c : row) out += "<mtd>" + c + "</mtd>";
        out += "</mtr>";
    }
    return out + "</mtable><mo>]</mo></mrow>";
}

std::string MathMLPrinter::print(const GiNaC::ex& e, int level) const {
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
        // Plain factors before sin/cos ones, as papers write them.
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
        if (is_a<numeric>(x) && GiNaC::ex_to<numeric>(x).is_negative()) return "<mfrac><mn>1</mn>" + print(GiNaC::pow(b, -x), 0) + "</mfrac>";
        return "<msup>" + print(b, 3) + print(x, 0) + "</msup>";
    }
    if (is_a<GiNaC::symbol>(e)) {
        std::string n = GiNaC::ex_to<GiNaC::symbol>(e).get_name();
        auto it = names_.find(n);
        return it != names_.end() ? it->second : mathml_symbol(n);
    }
    if (is_a<GiNaC::function>(e)) {
        std::string args;
        for (std::size_t i = 0; i < e.nops(); ++i) args += (i ? "<mo>,</mo>" : "") + print(e.op(i), 0);
        return "<mrow><mi>" + html_text(GiNaC::ex_to<GiNaC::function>(e).get_name()) + "</mi><mo>&#x2061;</mo>" + paren(args) + "</mrow>";
    }
    if (e.is_equal(GiNaC::Pi)) return "<mi>π</mi>";
    return "<mtext>" + html_text(stable_print(e)) + "</mtext>";
}

}  // namespace derive
