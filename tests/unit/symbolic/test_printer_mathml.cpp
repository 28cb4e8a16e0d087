// The MathML printer, one golden a construct: symbols, numbers, sums, products, fractions, powers, roots, functions, marks, matrices.
#include <doctest/doctest.h>

#include "symbolic/printer_mathml.hpp"

using namespace derive;
using GiNaC::ex;

namespace {
GiNaC::realsymbol a("a"), b("b"), x("x"), z("z"), theta1("theta1");
const MathMLPrinter mml;
std::string print(const ex& e) { return mml.expression(e); }
const std::string times = "<mo>&#x2062;</mo>";
const std::string mi_a = "<mi>a</mi>", mi_b = "<mi>b</mi>", mi_x = "<mi>x</mi>";
std::string paren(const std::string& s) { return "<mrow><mo>(</mo>" + s + "<mo>)</mo></mrow>"; }
std::string sin_of(const std::string& s) { return "<mrow><mi>sin</mi><mo>&#x2061;</mo>" + paren(s) + "</mrow>"; }
}  // namespace

TEST_CASE("symbols: by notation, or as the names map gives them") {
    CHECK(print(a) == mi_a);
    CHECK(print(theta1) == "<msub><mi>θ</mi><mn>1</mn></msub>");
    MathMLPrinter named(std::map<std::string, std::string>{{"a", "<mi>A</mi>"}});
    CHECK(named.expression(a) == "<mi>A</mi>");
    CHECK(named.expression(b) == mi_b);
}

TEST_CASE("numbers: integers, rationals as fractions, floats as shortest decimals, negatives with a minus") {
    CHECK(print(3) == "<mn>3</mn>");
    CHECK(print(-3) == "<mrow><mo>−</mo><mn>3</mn></mrow>");
    CHECK(print(GiNaC::numeric(1, 2)) == "<mfrac><mn>1</mn><mn>2</mn></mfrac>");
    CHECK(print(GiNaC::numeric(-3, 4)) == "<mrow><mo>−</mo><mfrac><mn>3</mn><mn>4</mn></mfrac></mrow>");
    CHECK(print(GiNaC::numeric(0.25)) == "<mn>0.25</mn>");
    CHECK(print(GiNaC::Pi) == "<mi>π</mi>");
}

TEST_CASE("sums: terms in text order, negative terms subtracted") {
    CHECK(print(b + a) == "<mrow>" + mi_a + "<mo>+</mo>" + mi_b + "</mrow>");
    // "-b" sorts before "a" in the text order, so the sum opens with the minus.
    CHECK(print(a - b) == "<mrow><mo>−</mo>" + mi_b + "<mo>+</mo>" + mi_a + "</mrow>");
    CHECK(print(a - 2 * b) == "<mrow><mo>−</mo><mrow><mn>2</mn>" + times + mi_b + "</mrow><mo>+</mo>" + mi_a + "</mrow>");
}

TEST_CASE("products: coefficient first, plain factors before sin and cos, a sum factor in parentheses") {
    CHECK(print(2 * b * a) == "<mrow><mn>2</mn>" + times + mi_a + times + mi_b + "</mrow>");
    CHECK(print(GiNaC::sin(x) * b) == "<mrow>" + mi_b + times + sin_of(mi_x) + "</mrow>");
    // z after cos in the text order, but plain factors go first.
    CHECK(print(GiNaC::cos(x) * z) == "<mrow><mi>z</mi>" + times + "<mrow><mi>cos</mi><mo>&#x2061;</mo>" + paren(mi_x) + "</mrow></mrow>");
    CHECK(print(-a * b) == "<mrow><mo>−</mo><mrow>" + mi_a + times + mi_b + "</mrow></mrow>");
    ex factored = GiNaC::mul(a, GiNaC::add(a, b));  // kept unexpanded
    CHECK(print(factored) == "<mrow>" + mi_a + times + paren("<mrow>" + mi_a + "<mo>+</mo>" + mi_b + "</mrow>") + "</mrow>");
}

TEST_CASE("fractions: negative powers and rational coefficients go below the bar") {
    CHECK(print(a / b) == "<mfrac><mrow>" + mi_a + "</mrow><mrow>" + mi_b + "</mrow></mfrac>");
    CHECK(print(a / 2) == "<mfrac><mrow>" + mi_a + "</mrow><mrow><mn>2</mn></mrow></mfrac>");
    CHECK(print(3 * a / (2 * b)) == "<mfrac><mrow><mn>3</mn>" + times + mi_a + "</mrow><mrow><mn>2</mn>" + times + mi_b + "</mrow></mfrac>");
    CHECK(print(GiNaC::pow(a, -2)) == "<mfrac><mn>1</mn><msup>" + mi_a + "<mn>2</mn></msup></mfrac>");
}

TEST_CASE("powers and roots: a compound base in parentheses, x^(1/2) as a root") {
    CHECK(print(GiNaC::pow(a, 2)) == "<msup>" + mi_a + "<mn>2</mn></msup>");
    CHECK(print(GiNaC::sqrt(a)) == "<msqrt>" + mi_a + "</msqrt>");
    CHECK(print(GiNaC::pow(a + b, 2)) == "<msup>" + paren("<mrow>" + mi_a + "<mo>+</mo>" + mi_b + "</mrow>") + "<mn>2</mn></msup>");
    CHECK(print(GiNaC::pow(a, GiNaC::numeric(1, 3))) == "<msup>" + mi_a + "<mfrac><mn>1</mn><mn>3</mn></mfrac></msup>");
    CHECK(print(GiNaC::pow(GiNaC::numeric(1, 2), a)) == "<msup>" + paren("<mfrac><mn>1</mn><mn>2</mn></mfrac>") + mi_a + "</msup>");
}

TEST_CASE("functions: name, function application, arguments in parentheses") {
    CHECK(print(GiNaC::sin(a)) == sin_of(mi_a));
    CHECK(print(GiNaC::atan2(a, b)) == "<mrow><mi>atan2</mi><mo>&#x2061;</mo>" + paren(mi_a + "<mo>,</mo>" + mi_b) + "</mrow>");
}

TEST_CASE("sum: marked terms get the class, stacked sums one term a row") {
    CHECK(mml.sum({b, a}, {true, false}, "only-paper") == "<mrow>" + mi_a + "<mrow class=\"only-paper\"><mo>+</mo>" + mi_b + "</mrow></mrow>");
    CHECK(mml.sum({}, {}, "") == "<mn>0</mn>");
    CHECK(mml.sum({a, b}, {false, false}, "", true) == "<mrow>" + mi_a + "<mo>+</mo>" + mi_b + "</mrow>");  // two terms fit a line
    CHECK(mml.sum({a, b, x}, {false, false, false}, "", true) ==
          "<mtable columnalign=\"left\"><mtr><mtd><mrow>" + mi_a + "</mrow></mtd></mtr><mtr><mtd><mrow><mo>+</mo>" + mi_b +
              "</mrow></mtd></mtr><mtr><mtd><mrow><mo>+</mo>" + mi_x + "</mrow></mtd></mtr></mtable>");
}

TEST_CASE("matrices: brackets around a table, a 1x1 matrix as its entry") {
    CHECK(mml.matrix(GiNaC::matrix{{a}, {b}}) == "<mrow><mo>[</mo><mtable><mtr><mtd>" + mi_a + "</mtd></mtr><mtr><mtd>" + mi_b +
                                                    "</mtd></mtr></mtable><mo>]</mo></mrow>");
    CHECK(mml.matrix(GiNaC::matrix{{a, b}}) == "<mrow><mo>[</mo><mtable><mtr><mtd>" + mi_a + "</mtd><mtd>" + mi_b +
                                                 "</mtd></mtr></mtable><mo>]</mo></mrow>");
    CHECK(mml.matrix(GiNaC::matrix{{a + b}}) == "<mrow>" + mi_a + "<mo>+</mo>" + mi_b + "</mrow>");
    CHECK(mml.matrix(GiNaC::matrix{{a + b + x}}, true) ==
          "<mtable columnalign=\"left\"><mtr><mtd><mrow>" + mi_a + "</mrow></mtd></mtr><mtr><mtd><mrow><mo>+</mo>" + mi_b +
              "</mrow></mtd></mtr><mtr><mtd><mrow><mo>+</mo>" + mi_x + "</mrow></mtd></mtr></mtable>");
}
