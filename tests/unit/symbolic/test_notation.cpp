// Names in TeX and MathML: the one splitter, the Greek table, and the text escapes, golden by golden.
#include <doctest/doctest.h>

#include "symbolic/notation.hpp"
#include "symbolic/printer.hpp"

using namespace derive;

namespace {
std::string split(const std::string& name) {
    NameParts p = split_name(name);
    return p.base + "|" + p.subscript;
}
}  // namespace

TEST_CASE("split_name: the first inner underscore, else trailing digits") {
    CHECK(split("theta_1") == "theta|1");
    CHECK(split("theta1") == "theta|1");
    CHECK(split("dtheta0") == "dtheta|0");
    CHECK(split("ddtheta12") == "ddtheta|12");
    CHECK(split("L0") == "L|0");
    CHECK(split("m_pole_tip") == "m|pole_tip");  // one subscript: the rest of the name
    CHECK(split("v2_pendulum") == "v2|pendulum");  // the underscore wins over digits
    CHECK(split("theta") == "theta|");
    CHECK(split("_x") == "_x|");  // a leading or trailing underscore does not split
    CHECK(split("x_") == "x_|");
    CHECK(split("x") == "x|");
    CHECK(split("12") == "1|2");  // the base keeps a character
}

TEST_CASE("greek_letter: the TeX names, small and capital") {
    REQUIRE(greek_letter("theta") != nullptr);
    CHECK(greek_letter("theta")->letter == std::string("θ"));
    CHECK_FALSE(greek_letter("theta")->capital);
    CHECK(greek_letter("omega")->letter == std::string("ω"));
    CHECK(greek_letter("epsilon")->letter == std::string("ε"));
    REQUIRE(greek_letter("Omega") != nullptr);
    CHECK(greek_letter("Omega")->letter == std::string("Ω"));
    CHECK(greek_letter("Omega")->capital);
    CHECK(greek_letter("omicron") == nullptr);  // TeX has no \omicron: it is Latin o
    CHECK(greek_letter("Alpha") == nullptr);    // nor \Alpha
    CHECK(greek_letter("thet") == nullptr);
    CHECK(greek_letter("dtheta") == nullptr);
}

TEST_CASE("tex_symbol: Greek bases as commands, digits and words as subscripts, dots over the base") {
    CHECK(tex_symbol("theta1") == "\\theta_{1}");
    CHECK(tex_symbol("theta_1") == "\\theta_{1}");
    CHECK(tex_symbol("theta1", 1) == "\\dot{\\theta}_{1}");
    CHECK(tex_symbol("theta1", 2) == "\\ddot{\\theta}_{1}");
    CHECK(tex_symbol("dtheta0") == "dtheta_{0}");
    CHECK(tex_symbol("L0") == "L_{0}");
    CHECK(tex_symbol("g") == "g");
    CHECK(tex_symbol("x_cart") == "x_{\\mathrm{cart}}");
    CHECK(tex_symbol("m_pole_tip") == "m_{\\mathrm{pole\\_tip}}");
    CHECK(tex_symbol("m_theta") == "m_{\\theta}");
    CHECK(tex_symbol("Omega") == "\\Omega");
    CHECK(tex_symbol("tau_Phi") == "\\tau_{\\Phi}");
    CHECK(tex_symbol("x_", 1) == "\\dot{x\\_}");
}

TEST_CASE("mathml_symbol: small Greek letters as characters, a word base upright, accents under the subscript") {
    CHECK(mathml_symbol("theta1") == "<msub><mi>θ</mi><mn>1</mn></msub>");
    CHECK(mathml_symbol("theta_1") == "<msub><mi>θ</mi><mn>1</mn></msub>");
    CHECK(mathml_symbol("I_o") == "<msub><mi>I</mi><mi>o</mi></msub>");
    CHECK(mathml_symbol("m_pole_tip") == "<msub><mi>m</mi><mi>pole_tip</mi></msub>");
    CHECK(mathml_symbol("dtheta0") == "<msub><mi mathvariant=\"normal\">dtheta</mi><mn>0</mn></msub>");
    CHECK(mathml_symbol("x") == "<mi>x</mi>");
    CHECK(mathml_symbol("theta0", "&#x2D9;") == "<msub><mover accent=\"true\"><mi>θ</mi><mo>&#x2D9;</mo></mover><mn>0</mn></msub>");
    CHECK(mathml_symbol("x", "&#xA8;") == "<mover accent=\"true\"><mi>x</mi><mo>&#xA8;</mo></mover>");
    CHECK(mathml_symbol("m_theta") == "<msub><mi>m</mi><mi>theta</mi></msub>");  // subscripts stay words
    CHECK(mathml_symbol("Omega") == "<mi mathvariant=\"normal\">Omega</mi>");   // capitals are spelled out
}

TEST_CASE("the LaTeX printer names symbols with tex_symbol") {
    GiNaC::realsymbol theta1("theta1"), m_pole_tip("m_pole_tip");
    PrintStyle latex;
    latex.syntax = Syntax::latex;
    CHECK(print_expression(theta1, latex) == "\\theta_{1}");
    CHECK(print_expression(m_pole_tip, latex) == "m_{\\mathrm{pole\\_tip}}");
    CHECK(latex_print(theta1) == "\\theta_{1}");
}

TEST_CASE("html_text escapes the four characters of markup") {
    CHECK(html_text("a<b & \"c\">d") == "a&lt;b &amp; &quot;c&quot;&gt;d");
    CHECK(html_text("θ'x") == "θ'x");
}

TEST_CASE("latex_text: specials escaped, Latin-1 kept, small Greek as math, the rest '?'") {
    CHECK(latex_text("furuta_paper") == "furuta\\_paper");
    CHECK(latex_text("50% & $1 #2 {x}") == "50\\% \\& \\$1 \\#2 \\{x\\}");
    CHECK(latex_text("a\\b^c~d<e>f|g") == "a\\textbackslash{}b\\textasciicircum{}c\\textasciitilde{}d\\textless{}e\\textgreater{}f\\textbar{}g");
    CHECK(latex_text("café") == "café");
    CHECK(latex_text("2×3") == "2\\ensuremath{\\times}3");
    CHECK(latex_text("θ") == "\\ensuremath{\\theta}");
    CHECK(latex_text("ω") == "\\ensuremath{\\omega}");
    CHECK(latex_text("σς") == "\\ensuremath{\\sigma}\\ensuremath{\\varsigma}");
    CHECK(latex_text("ο") == "o");  // omicron
    CHECK(latex_text("Ω") == "?");  // capitals pdflatex's inputenc has no glyph for
    CHECK(latex_text("÷") == "?");
    CHECK(latex_text("€") == "?");
}
