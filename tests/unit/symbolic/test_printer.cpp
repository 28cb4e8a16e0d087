// Goldens per printer construct, in every syntax: GiNaC text, LaTeX, C++ (T(...) literals) and C.
#include <doctest/doctest.h>

#include "symbolic/lowering.hpp"
#include "symbolic/printer.hpp"

using namespace derive;
using GiNaC::ex;
using GiNaC::numeric;

namespace {

GiNaC::symbol x("x"), y("y"), z("z"), a("a"), b("b");

struct Printed {
    std::string ginac, latex, cpp, c;
};

Printed print_all(const ex& e) {
    PrintStyle tex;
    tex.syntax = Syntax::latex;
    CStyle c;
    c.language = CLanguage::c;
    return {stable_print(e), print_expression(e, tex), print_c(e, CStyle{}), print_c(e, c)};
}

// One construct in the four syntaxes; a failure names the syntax.
void check_prints(const ex& e, const std::string& ginac, const std::string& latex, const std::string& cpp, const std::string& c) {
    const Printed p = print_all(e);
    CHECK_MESSAGE(p.ginac == ginac, "GiNaC text: " << p.ginac);
    CHECK_MESSAGE(p.latex == latex, "LaTeX: " << p.latex);
    CHECK_MESSAGE(p.cpp == cpp, "C++: " << p.cpp);
    CHECK_MESSAGE(p.c == c, "C: " << p.c);
}

}  // namespace

TEST_CASE("symbols and numbers") {
    check_prints(x, "x", "x", "x", "x");
    check_prints(3, "3", "3", "T(3.0)", "3.0");
    check_prints(-3, "-3", "-3", "-T(3.0)", "-3.0");
    check_prints(numeric(1, 2), "1/2", "\\frac{1}{2}", "T(0.5)", "0.5");
    check_prints(numeric(-2, 3), "-2/3", "-\\frac{2}{3}", "-T(0.6666666666666666)", "-0.6666666666666666");
    // The shortest decimal that reads back as the same double.
    check_prints(numeric(1, 10), "1/10", "\\frac{1}{10}", "T(0.1)", "0.1");
    check_prints(GiNaC::Pi, "Pi", "\\pi", "T(3.141592653589793)", "3.141592653589793");
}

TEST_CASE("sums: positive terms first, then by text; a subtraction for a negative term") {
    check_prints(y + x, "x + y", "x + y", "x + y", "x + y");
    check_prints(x - y, "x - y", "x - y", "x - y", "x - y");
    check_prints(-x - y, "-x - y", "-x - y", "-x - y", "-x - y");
    check_prints(x - 1, "x - 1", "x - 1", "x - T(1.0)", "x - 1.0");
    check_prints(2 * x - 3 * y + numeric(1, 2), "1/2 + 2*x - 3*y", "\\frac{1}{2} + 2 x - 3 y", "T(0.5) + T(2.0)*x - T(3.0)*y",
                 "0.5 + 2.0*x - 3.0*y");
}

TEST_CASE("products: one number factor, the sign outside, sin/cos last") {
    check_prints(x * y, "x*y", "x y", "x*y", "x*y");
    check_prints(2 * x * y, "2*x*y", "2 x y", "T(2.0)*x*y", "2.0*x*y");
    check_prints(-x * y, "-x*y", "-x y", "-x*y", "-x*y");
    // The C family never divides by a constant: 1/2 is the factor 0.5.
    check_prints(numeric(1, 2) * x, "x/2", "\\frac{x}{2}", "T(0.5)*x", "0.5*x");
    check_prints(numeric(-3, 4) * x * y, "-3*x*y/4", "-\\frac{3 x y}{4}", "-T(0.75)*x*y", "-0.75*x*y");
    check_prints(a * GiNaC::sin(y) * GiNaC::cos(x), "a*cos(x)*sin(y)", "a \\cos(x) \\sin(y)", "a*cos(x)*sin(y)", "a*cos(x)*sin(y)");
    check_prints(a * (x + y), "a*(x + y)", "a (x + y)", "a*(x + y)", "a*(x + y)");
    check_prints(2 * GiNaC::Pi * x, "2*Pi*x", "2 \\pi x", "T(2.0)*T(3.141592653589793)*x", "2.0*3.141592653589793*x");
}

TEST_CASE("divisions: negative exponents as one denominator") {
    check_prints(x / y, "x/y", "\\frac{x}{y}", "x/y", "x/y");
    check_prints(x / (y * z), "x/(y*z)", "\\frac{x}{y z}", "x/(y*z)", "x/(y*z)");
    check_prints(2 * x / (3 * y), "2*x/(3*y)", "\\frac{2 x}{3 y}", "T(0.6666666666666666)*x/y", "0.6666666666666666*x/y");
    check_prints(1 / x, "1/x", "\\frac{1}{x}", "T(1.0)/x", "1.0/x");
    check_prints(-1 / x, "-1/x", "-\\frac{1}{x}", "-T(1.0)/x", "-1.0/x");
    check_prints(2 / x, "2/x", "\\frac{2}{x}", "T(2.0)/x", "2.0/x");
    check_prints(1 / (x + y), "1/(x + y)", "\\frac{1}{x + y}", "T(1.0)/(x + y)", "1.0/(x + y)");
}

TEST_CASE("integer powers: products in the C family, positive and negative") {
    check_prints(GiNaC::pow(x, 2), "x^2", "x^{2}", "x*x", "x*x");
    check_prints(GiNaC::pow(x, 3), "x^3", "x^{3}", "x*x*x", "x*x*x");
    check_prints(GiNaC::pow(x, -2), "1/x^2", "\\frac{1}{x^{2}}", "T(1.0)/(x*x)", "1.0/(x*x)");
    check_prints(x * GiNaC::pow(y, -2), "x/y^2", "\\frac{x}{y^{2}}", "x/(y*y)", "x/(y*y)");
    check_prints(GiNaC::pow(GiNaC::sin(x), 2), "sin(x)^2", "\\sin(x)^{2}", "sin(x)*sin(x)", "sin(x)*sin(x)");
    check_prints(GiNaC::pow(x + y, 2), "(x + y)^2", "\\left(x + y\\right)^{2}", "(x + y)*(x + y)", "(x + y)*(x + y)");
}

TEST_CASE("square roots: x^(1/2) as sqrt, x^(-1/2) as a division by sqrt") {
    check_prints(GiNaC::sqrt(x), "sqrt(x)", "\\sqrt{x}", "sqrt(x)", "sqrt(x)");
    check_prints(GiNaC::pow(x, numeric(-1, 2)), "x^(-1/2)", "x^{-\\frac{1}{2}}", "T(1.0)/sqrt(x)", "1.0/sqrt(x)");
    check_prints(y * GiNaC::pow(x, numeric(-1, 2)), "y/sqrt(x)", "\\frac{y}{\\sqrt{x}}", "y/sqrt(x)", "y/sqrt(x)");
    check_prints(GiNaC::sqrt(x * x + y * y), "sqrt(x^2 + y^2)", "\\sqrt{x^{2} + y^{2}}", "sqrt(x*x + y*y)", "sqrt(x*x + y*y)");
    check_prints(GiNaC::pow(x * x + 1, numeric(-1, 2)), "(1 + x^2)^(-1/2)", "\\left(1 + x^{2}\\right)^{-\\frac{1}{2}}",
                 "T(1.0)/sqrt(T(1.0) + x*x)", "1.0/sqrt(1.0 + x*x)");
}

TEST_CASE("other rational and symbolic powers: pow") {
    check_prints(GiNaC::pow(x, numeric(3, 2)), "x^(3/2)", "x^{\\frac{3}{2}}", "pow(x, T(1.5))", "pow(x, 1.5)");
    check_prints(GiNaC::pow(x, numeric(-3, 2)), "x^(-3/2)", "x^{-\\frac{3}{2}}", "pow(x, -T(1.5))", "pow(x, -1.5)");
    check_prints(GiNaC::pow(x, numeric(1, 3)), "x^(1/3)", "x^{\\frac{1}{3}}", "pow(x, T(0.3333333333333333))", "pow(x, 0.3333333333333333)");
    check_prints(GiNaC::pow(x, y), "x^y", "x^{y}", "pow(x, y)", "pow(x, y)");
    check_prints(GiNaC::pow(x, a * b), "x^(a*b)", "x^{a b}", "pow(x, a*b)", "pow(x, a*b)");
}

TEST_CASE("functions: C's abs is fabs") {
    check_prints(GiNaC::sin(x), "sin(x)", "\\sin(x)", "sin(x)", "sin(x)");
    check_prints(GiNaC::cos(x), "cos(x)", "\\cos(x)", "cos(x)", "cos(x)");
    check_prints(GiNaC::tan(x), "tan(x)", "\\tan(x)", "tan(x)", "tan(x)");
    check_prints(GiNaC::exp(x), "exp(x)", "\\exp(x)", "exp(x)", "exp(x)");
    check_prints(GiNaC::log(x), "log(x)", "\\log(x)", "log(x)", "log(x)");
    check_prints(GiNaC::abs(x), "abs(x)", "\\abs(x)", "abs(x)", "fabs(x)");
    check_prints(GiNaC::sin(x) + GiNaC::cos(x), "cos(x) + sin(x)", "\\cos(x) + \\sin(x)", "cos(x) + sin(x)", "cos(x) + sin(x)");
}

TEST_CASE("nested expressions, and a sum's sign moved out of a power") {
    check_prints(a * GiNaC::sin(x + 2 * y) / (b - GiNaC::pow(GiNaC::cos(z), 2)), "a*sin(2*y + x)/(b - cos(z)^2)",
                 "\\frac{a \\sin(2 y + x)}{b - \\cos(z)^{2}}", "a*sin(T(2.0)*y + x)/(b - cos(z)*cos(z))",
                 "a*sin(2.0*y + x)/(b - cos(z)*cos(z))");
    // 1/(1 - x)^3 is written over x - 1, whatever sign GiNaC's hash order gave the sum.
    check_prints(GiNaC::pow(1 - x, -3), "-1/(x - 1)^3", "-\\frac{1}{\\left(x - 1\\right)^{3}}",
                 "-T(1.0)/((x - T(1.0))*(x - T(1.0))*(x - T(1.0)))", "-1.0/((x - 1.0)*(x - 1.0)*(x - 1.0))");
}

TEST_CASE("symbol names and the scalar type come from the style") {
    CStyle style;
    style.scalar = "Scalar";
    style.symbol_name = [](const GiNaC::symbol& s) { return s.get_name() == "x" ? std::string("q[0]") : "p." + s.get_name(); };
    CHECK(print_c(numeric(1, 2) * x * a + 1, style) == "Scalar(1.0) + Scalar(0.5)*p.a*q[0]");
    // The order follows the GiNaC names (a before x), never the printed ones (p.a after q[0]).
    CHECK(print_c(x * a, style) == "p.a*q[0]");
    PrintStyle tex;
    tex.syntax = Syntax::latex;
    tex.symbol_name = [](const GiNaC::symbol& s) { return "\\theta_{" + s.get_name() + "}"; };
    CHECK(print_expression(GiNaC::sin(x) * a, tex) == "\\theta_{a} \\sin(\\theta_{x})");
}
