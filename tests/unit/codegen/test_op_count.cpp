// Operation counts of hand-written expressions, by hand and against the C text they print as.
#include <doctest/doctest.h>

#include <cctype>

#include "codegen/op_count.hpp"
#include "symbolic/lowering.hpp"

using namespace derive;
using GiNaC::ex;
using GiNaC::numeric;

namespace {

GiNaC::symbol x("x"), y("y"), z("z"), a("a"), b("b");

// Counted in the printed C text, independently of the lowering: a binary + or -, each *, each
// /, and each call by name. A '-' is binary after an operand (a name, a literal, ')').
OpCount count_text(const std::string& t) {
    OpCount c;
    char previous = 0;  // last non-space character
    for (std::size_t i = 0; i < t.size(); ++i) {
        char ch = t[i];
        if (ch == ' ') continue;
        if (ch == '+') ++c.additions;
        if (ch == '-' && previous && (std::isalnum(static_cast<unsigned char>(previous)) || previous == ')' || previous == '.')) ++c.additions;
        if (ch == '*') ++c.multiplications;
        if (ch == '/') ++c.divisions;
        if (std::isalpha(static_cast<unsigned char>(ch)) && !(previous && (std::isalnum(static_cast<unsigned char>(previous)) || previous == '_'))) {
            std::size_t end = i;
            while (end < t.size() && (std::isalnum(static_cast<unsigned char>(t[end])) || t[end] == '_')) ++end;
            std::string name = t.substr(i, end - i);
            if (end < t.size() && t[end] == '(') {
                if (name == "sin" || name == "cos" || name == "tan") ++c.trig_calls;
                else if (name == "sqrt") ++c.sqrt_calls;
                else ++c.other_calls;
            }
            i = end - 1;
            ch = t[i];
        }
        previous = ch;
    }
    return c;
}

std::string c_text(const ex& e) {
    CStyle style;
    style.language = CLanguage::c;
    return print_c(e, style);
}

}  // namespace

TEST_CASE("counts by hand") {
    CHECK(count_operations(x + y - z).str() == "2 add, 0 mul, 0 div, 0 sin/cos, 0 sqrt (2 in all)");
    CHECK(count_operations(-x * y).str() == "0 add, 1 mul, 0 div, 0 sin/cos, 0 sqrt (1 in all)");          // a sign is free
    CHECK(count_operations(numeric(1, 2) * x).str() == "0 add, 1 mul, 0 div, 0 sin/cos, 0 sqrt (1 in all)");  // 0.5*x
    CHECK(count_operations(2 * x / (y * z)).str() == "0 add, 2 mul, 1 div, 0 sin/cos, 0 sqrt (3 in all)");    // 2.0*x/(y*z)
    CHECK(count_operations(GiNaC::pow(x, 3)).str() == "0 add, 2 mul, 0 div, 0 sin/cos, 0 sqrt (2 in all)");
    CHECK(count_operations(GiNaC::pow(x, -2)).str() == "0 add, 1 mul, 1 div, 0 sin/cos, 0 sqrt (2 in all)");
    CHECK(count_operations(GiNaC::sqrt(x)).str() == "0 add, 0 mul, 0 div, 0 sin/cos, 1 sqrt (1 in all)");
    // 1/sqrt(x): a division and a sqrt, no pow.
    CHECK(count_operations(GiNaC::pow(x, numeric(-1, 2))).str() == "0 add, 0 mul, 1 div, 0 sin/cos, 1 sqrt (2 in all)");
    CHECK(count_operations(GiNaC::pow(x, numeric(3, 2))).str() == "0 add, 0 mul, 0 div, 0 sin/cos, 0 sqrt, 1 other calls (1 in all)");
    // pow(x, a*b): the exponent's product counts too.
    CHECK(count_operations(GiNaC::pow(x, a * b)).str() == "0 add, 1 mul, 0 div, 0 sin/cos, 0 sqrt, 1 other calls (2 in all)");
    // sin(x)*sin(x): the text calls sin twice.
    CHECK(count_operations(GiNaC::pow(GiNaC::sin(x), 2)).str() == "0 add, 1 mul, 0 div, 2 sin/cos, 0 sqrt (3 in all)");
    // (x + y)*(x + y)*(x + y): the sum is written, and added, three times.
    CHECK(count_operations(GiNaC::pow(x + y, 3)).str() == "3 add, 2 mul, 0 div, 0 sin/cos, 0 sqrt (5 in all)");
    CHECK(count_operations(GiNaC::exp(x) + GiNaC::abs(y)).str() == "1 add, 0 mul, 0 div, 0 sin/cos, 0 sqrt, 2 other calls (3 in all)");
}

TEST_CASE("every count is the count of the printed C text") {
    const std::vector<ex> cases = {
        x,
        -3,
        numeric(-2, 3) * x,
        2 * x - 3 * y + numeric(1, 2),
        -x - y,
        a * (x + y),
        x / (y * z),
        -1 / x,
        GiNaC::pow(x, -3),
        y * GiNaC::pow(x, numeric(-1, 2)),
        GiNaC::pow(x * x + 1, numeric(-1, 2)),
        GiNaC::pow(x, numeric(-3, 2)),
        GiNaC::pow(GiNaC::cos(x) + y, 2) * GiNaC::sin(x),
        GiNaC::pow(1 - x, -3),
        a * GiNaC::sin(x + 2 * y) / (b - GiNaC::pow(GiNaC::cos(z), 2)),
        GiNaC::sqrt(a * a + b * GiNaC::pow(GiNaC::sin(x), 2)) / (1 + GiNaC::tan(y)),
        GiNaC::Pi * x * GiNaC::exp(-y) + GiNaC::log(z) - GiNaC::abs(a),
    };
    for (const ex& e : cases) {
        const std::string text = c_text(e);
        INFO(text);
        CHECK(count_operations(e).str() == count_text(text).str());
    }
}

TEST_CASE("a lowered expression counts the same as the expression") {
    const ex e = a * GiNaC::sin(x + 2 * y) / (b - GiNaC::pow(GiNaC::cos(z), 2));
    CHECK(count_operations(lower_to_c(e)).str() == count_operations(e).str());
}
