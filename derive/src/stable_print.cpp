// Recursive printer: sums and products with sorted operands; minimal parentheses.
#include "stable_print.hpp"

#include <algorithm>
#include <cctype>
#include <sstream>
#include <vector>

namespace derive {
namespace {

using GiNaC::ex;

// Binding strength of the printed form: 0 sum, 1 product, 2 power, 3 atom.
struct Printed {
    std::string text;
    int level;
};

std::string numeric_text(const GiNaC::numeric& n) {
    std::ostringstream s;
    s << ex(n);
    return s.str();
}

Printed print(const ex& e);

std::string wrap(const Printed& p, int need) { return p.level < need ? "(" + p.text + ")" : p.text; }

Printed print_add(const ex& e) {
    std::vector<std::string> terms;
    for (std::size_t i = 0; i < e.nops(); ++i) terms.push_back(print(e.op(i)).text);
    // Positive terms first reads best; within each sign, alphabetical.
    std::sort(terms.begin(), terms.end(), [](const std::string& a, const std::string& b) {
        bool na = a[0] == '-', nb = b[0] == '-';
        return na != nb ? nb : a < b;
    });
    std::string out = terms[0];
    for (std::size_t i = 1; i < terms.size(); ++i)
        out += terms[i][0] == '-' ? " - " + terms[i].substr(1) : " + " + terms[i];
    return {out, 0};
}

Printed print_mul(const ex& e) {
    GiNaC::numeric coeff = 1;
    std::vector<std::string> numer, denom;
    for (std::size_t i = 0; i < e.nops(); ++i) {
        ex f = e.op(i);
        if (GiNaC::is_a<GiNaC::numeric>(f)) {
            coeff *= GiNaC::ex_to<GiNaC::numeric>(f);
        } else if (GiNaC::is_a<GiNaC::power>(f) && GiNaC::is_a<GiNaC::numeric>(f.op(1)) &&
                   GiNaC::ex_to<GiNaC::numeric>(f.op(1)).is_negative()) {
            ex inverse = GiNaC::pow(f.op(0), -f.op(1));
            denom.push_back(wrap(print(inverse), 2));
        } else {
            numer.push_back(wrap(print(f), 1));
        }
    }
    // Plain factors before sin/cos ones, as papers write them; case-insensitive within each.
    auto factor_order = [](const std::string& a, const std::string& b) {
        auto is_trig = [](const std::string& f) { return f.rfind("sin(", 0) == 0 || f.rfind("cos(", 0) == 0 || f.rfind("tan(", 0) == 0; };
        if (is_trig(a) != is_trig(b)) return is_trig(b);
        std::string la = a, lb = b;
        for (auto& c : la) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        for (auto& c : lb) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
        return la != lb ? la < lb : a < b;
    };
    std::sort(numer.begin(), numer.end(), factor_order);
    std::sort(denom.begin(), denom.end(), factor_order);
    bool negative = coeff.is_negative();
    if (negative) coeff = -coeff;
    std::string out;
    GiNaC::numeric num = coeff.numer(), den = coeff.denom();
    if (num != 1 || numer.empty()) out = numeric_text(num);
    for (const auto& f : numer) out += (out.empty() ? "" : "*") + f;
    if (den != 1) denom.insert(denom.begin(), numeric_text(den));
    for (const auto& f : denom) out += "/" + f;
    return {(negative ? "-" : "") + out, negative ? 0 : 1};
}

Printed print(const ex& e) {
    if (GiNaC::is_a<GiNaC::add>(e)) return print_add(e);
    if (GiNaC::is_a<GiNaC::mul>(e)) return print_mul(e);
    if (GiNaC::is_a<GiNaC::numeric>(e)) {
        const auto& n = GiNaC::ex_to<GiNaC::numeric>(e);
        std::string t = numeric_text(n);
        return {t, n.is_negative() || !n.is_integer() ? 0 : 3};
    }
    if (GiNaC::is_a<GiNaC::power>(e)) {
        ex base = e.op(0), exponent = e.op(1);
        if (exponent.is_equal(GiNaC::numeric(1, 2))) return {"sqrt(" + print(base).text + ")", 3};
        if (GiNaC::is_a<GiNaC::numeric>(exponent) && GiNaC::ex_to<GiNaC::numeric>(exponent).is_negative())
            return {"1/" + wrap(print(GiNaC::pow(base, -exponent)), 2), 1};
        return {wrap(print(base), 3) + "^" + wrap(print(exponent), 3), 2};
    }
    if (GiNaC::is_a<GiNaC::function>(e)) {
        std::string out = GiNaC::ex_to<GiNaC::function>(e).get_name() + "(";
        for (std::size_t i = 0; i < e.nops(); ++i) out += (i ? ", " : "") + print(e.op(i)).text;
        return {out + ")", 3};
    }
    std::ostringstream s;
    s << e;
    return {s.str(), 3};
}

}  // namespace

std::string stable_print(const ex& e) { return print(e).text; }

}  // namespace derive
