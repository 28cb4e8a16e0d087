// Recursive-descent parser: expression := sum; builds GiNaC expressions directly.
#include "symbolic/expression_parser.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <functional>

#include "symbolic/real_constants.hpp"

namespace derive {
namespace {

using GiNaC::ex;

const std::map<std::string, std::function<ex(const ex&)>>& unary_functions() {
    static const std::map<std::string, std::function<ex(const ex&)>> table = {
        {"sin", [](const ex& x) { return GiNaC::sin(x); }},
        {"cos", [](const ex& x) { return GiNaC::cos(x); }},
        {"tan", [](const ex& x) { return GiNaC::tan(x); }},
        {"sqrt", [](const ex& x) { return GiNaC::sqrt(x); }},
        {"exp", [](const ex& x) { return GiNaC::exp(x); }},
        {"log", [](const ex& x) { return GiNaC::log(x); }},
        {"abs", [](const ex& x) { return GiNaC::abs(x); }},
    };
    return table;
}

class Parser {
public:
    Parser(const std::string& text, const SymbolTable& symbols, std::function<SourcePos(std::size_t)> where, const RefusedNames& refused)
        : text_(text), symbols_(symbols), refused_(refused), where_(std::move(where)) {}

    ex parse() {
        skip_space();
        if (at_end()) fail(pos_, "empty expression");
        ex e = sum();
        skip_space();
        if (!at_end()) fail(pos_, "unexpected '" + character_at(pos_) + "'");
        if (expanded_terms(e) > max_expanded_terms)
            fail(0, "expression would expand to more than " + std::to_string(static_cast<long>(max_expanded_terms)) + " terms");
        return e;
    }

    // An upper bound on the number of terms of e.expand(), without expanding; saturates.
    static double expanded_terms(const ex& e) {
        constexpr double cap = 1e30;
        if (GiNaC::is_a<GiNaC::add>(e)) {
            double n = 0;
            for (std::size_t i = 0; i < e.nops(); ++i) n = std::min(cap, n + expanded_terms(e.op(i)));
            return n;
        }
        if (GiNaC::is_a<GiNaC::mul>(e)) {
            double n = 1;
            for (std::size_t i = 0; i < e.nops(); ++i) n = std::min(cap, n * expanded_terms(e.op(i)));
            return n;
        }
        if (GiNaC::is_a<GiNaC::power>(e) && GiNaC::is_a<GiNaC::numeric>(e.op(1)) &&
            GiNaC::ex_to<GiNaC::numeric>(e.op(1)).is_pos_integer()) {
            double base = expanded_terms(e.op(0));
            return base <= 1 ? 1 : std::min(cap, std::pow(base, GiNaC::ex_to<GiNaC::numeric>(e.op(1)).to_double()));
        }
        return 1;  // symbols, numbers, function calls, other powers: one term each
    }

private:
    // Bits of the larger of numerator and denominator (real and imaginary parts alike).
    static long bits(const GiNaC::numeric& n) {
        auto of = [](const GiNaC::numeric& r) {
            return static_cast<long>(std::max(GiNaC::abs(GiNaC::numer(r)).int_length(), GiNaC::abs(GiNaC::denom(r)).int_length()));
        };
        return std::max(of(n.real()), of(n.imag()));
    }

    [[noreturn]] void fail(std::size_t at, const std::string& what) const {
        throw InputError(where_(at), what + " in expression \"" + excerpt() + "\"");
    }

    // One line, whatever the expression spans: each run of white space shows as one space.
    std::string excerpt() const {
        std::string flat;
        for (char c : text_) {
            bool space = std::isspace(static_cast<unsigned char>(c));
            if (!space) flat += c;
            else if (!flat.empty() && flat.back() != ' ') flat += ' ';
        }
        while (!flat.empty() && flat.back() == ' ') flat.pop_back();
        return flat.size() <= 60 ? flat : flat.substr(0, 57) + "...";
    }

    // The whole UTF-8 sequence at `at`, so that a message never holds half a character.
    std::string character_at(std::size_t at) const {
        std::size_t end = at + 1;
        while (end < text_.size() && (static_cast<unsigned char>(text_[end]) >> 6) == 0x2) ++end;
        return text_.substr(at, end - at);
    }

    bool at_end() const { return pos_ >= text_.size(); }
    void skip_space() {
        while (!at_end() && std::isspace(static_cast<unsigned char>(text_[pos_]))) ++pos_;
    }
    bool accept(char c) {
        skip_space();
        if (!at_end() && text_[pos_] == c) {
            ++pos_;
            return true;
        }
        return false;
    }

    // Each nesting level goes through here, so the depth limit covers parentheses,
    // unary signs and right-associative powers alike.
    struct DepthGuard {
        Parser& p;
        explicit DepthGuard(Parser& parser) : p(parser) {
            if (++p.depth_ > max_expression_depth)
                p.fail(p.pos_, "expression nested deeper than " + std::to_string(max_expression_depth) + " levels");
        }
        ~DepthGuard() { --p.depth_; }
    };

    // GiNaC evaluates as it builds; 1/0 or 0^-1 throw here, reported at the operator. Exact
    // numbers stay within max_number_bits: ((2^64)^64)^64 has 262 144 bits, and every later
    // step of the derivation would carry them.
    // sqrt(-1) becomes I, and a constant may leave the range of a double: both are reported
    // at the operator or function that makes them.
    template <class F>
    ex guarded(std::size_t at, F&& build) const {
        ex result;
        try {
            result = build();
            if (GiNaC::is_a<GiNaC::numeric>(result) && bits(GiNaC::ex_to<GiNaC::numeric>(result)) > max_number_bits)
                fail(at, "number larger than 2^" + std::to_string(max_number_bits) + " (far beyond a double)");
        } catch (const InputError&) {
            throw;
        } catch (const GiNaC::pole_error&) {
            fail(at, "division by zero");
        } catch (const std::exception& e) {
            fail(at, std::string("cannot evaluate: ") + e.what());
        }
        if (auto why = unrepresentable_constant(result)) fail(at, *why);
        return result;
    }

    ex sum() {
        DepthGuard guard(*this);
        ex result = product();
        for (;;) {
            skip_space();
            std::size_t at = pos_;
            if (accept('+')) {
                ex rhs = product();
                result = guarded(at, [&] { return result + rhs; });
            } else if (accept('-')) {
                ex rhs = product();
                result = guarded(at, [&] { return result - rhs; });
            } else {
                return result;
            }
        }
    }

    ex product() {
        ex result = unary();
        for (;;) {
            skip_space();
            std::size_t at = pos_;
            if (accept('*')) {
                ex rhs = unary();
                result = guarded(at, [&] { return result * rhs; });
            } else if (accept('/')) {
                ex rhs = unary();
                result = guarded(at, [&] { return result / rhs; });
            } else {
                return result;
            }
        }
    }

    ex unary() {
        DepthGuard guard(*this);
        if (accept('-')) return -unary();
        if (accept('+')) return unary();
        return power();
    }

    ex power() {
        ex base = primary();
        skip_space();
        std::size_t at = pos_;
        if (accept('^')) {
            ex exponent = unary();  // right associative: a^b^c = a^(b^c); a^-1 allowed
            if (GiNaC::is_a<GiNaC::numeric>(exponent) && GiNaC::ex_to<GiNaC::numeric>(exponent).is_integer() &&
                GiNaC::abs(GiNaC::ex_to<GiNaC::numeric>(exponent)) > max_integer_exponent)
                fail(at, "exponent larger than " + std::to_string(max_integer_exponent));
            // Before computing it: the size of a numeric power follows from its operands'.
            if (GiNaC::is_a<GiNaC::numeric>(base) && GiNaC::is_a<GiNaC::numeric>(exponent) &&
                GiNaC::ex_to<GiNaC::numeric>(exponent).is_integer() &&
                static_cast<double>(bits(GiNaC::ex_to<GiNaC::numeric>(base))) *
                        std::fabs(GiNaC::ex_to<GiNaC::numeric>(exponent).to_double()) > max_number_bits)
                fail(at, "number larger than 2^" + std::to_string(max_number_bits) + " (far beyond a double)");
            return guarded(at, [&] { return GiNaC::pow(base, exponent); });
        }
        return base;
    }

    ex primary() {
        DepthGuard guard(*this);
        skip_space();
        if (at_end()) fail(pos_, "expression ends where a value was expected");
        char c = text_[pos_];
        if (c == '(') {
            std::size_t open = pos_++;
            ex e = sum();
            if (!accept(')')) fail(at_end() ? open : pos_, "unbalanced '(': expected ')'");
            return e;
        }
        if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') return number();
        if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') return identifier();
        fail(pos_, "unexpected '" + character_at(pos_) + "'");
    }

    ex number() {
        std::size_t begin = pos_;
        std::string digits;
        long decimals = 0;
        bool point = false;
        while (!at_end() && (std::isdigit(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '.')) {
            if (text_[pos_] == '.') {
                if (point) fail(pos_, "malformed number");
                point = true;
            } else {
                digits += text_[pos_];
                if (point) ++decimals;
            }
            ++pos_;
        }
        if (digits.empty()) fail(begin, "malformed number");
        long exponent = 0;
        if (!at_end() && (text_[pos_] == 'e' || text_[pos_] == 'E')) {
            std::size_t epos = pos_++;
            int sign = 1;
            if (!at_end() && (text_[pos_] == '+' || text_[pos_] == '-')) sign = text_[pos_++] == '-' ? -1 : 1;
            std::string e;
            while (!at_end() && std::isdigit(static_cast<unsigned char>(text_[pos_]))) e += text_[pos_++];
            if (e.empty() || e.size() > 4) fail(epos, "malformed exponent in number");
            exponent = sign * std::stol(e);
        }
        if (digits.size() > 40) fail(begin, "number has too many digits");
        GiNaC::numeric value(digits.c_str());
        long shift = exponent - decimals;
        GiNaC::numeric ten(10);
        value *= GiNaC::pow(ten, GiNaC::numeric(shift));
        if (auto why = unrepresentable_constant(value)) fail(begin, *why);
        return value;
    }

    ex identifier() {
        std::size_t begin = pos_;
        while (!at_end() && (std::isalnum(static_cast<unsigned char>(text_[pos_])) || text_[pos_] == '_')) ++pos_;
        std::string name = text_.substr(begin, pos_ - begin);
        skip_space();
        if (!at_end() && text_[pos_] == '(') {
            auto f = unary_functions().find(name);
            if (f == unary_functions().end()) fail(begin, "unknown function '" + name + "'");
            ++pos_;
            ex arg = sum();
            if (accept(',')) fail(pos_ - 1, "function '" + name + "' takes one argument");
            if (!accept(')')) fail(pos_, "expected ')' after the argument of '" + name + "'");
            return guarded(begin, [&] { return f->second(arg); });
        }
        auto s = symbols_.find(name);
        if (s != symbols_.end()) {
            if (auto r = refused_.find(name); r != refused_.end()) fail(begin, r->second);
            return s->second;
        }
        if (name == "Pi") return GiNaC::Pi;
        fail(begin, "unknown symbol '" + name + "'");
    }

    const std::string& text_;
    const SymbolTable& symbols_;
    const RefusedNames& refused_;
    std::function<SourcePos(std::size_t)> where_;
    std::size_t pos_ = 0;
    int depth_ = 0;
};

}  // namespace

GiNaC::ex parse_expression(const std::string& text, const SymbolTable& symbols, const SourcePos& start,
                           const RefusedNames& refused) {
    return Parser(text, symbols, [start](std::size_t at) { return start.shifted(static_cast<int>(at)); }, refused).parse();
}

GiNaC::ex parse_expression(const std::string& text, const SymbolTable& symbols,
                           const std::function<SourcePos(std::size_t)>& where, const RefusedNames& refused) {
    return Parser(text, symbols, where, refused).parse();
}

}  // namespace derive
