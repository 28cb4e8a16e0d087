// How a symbol's name is written in TeX and MathML: one name splitter, one Greek table, and the two text escapes.
#pragma once

#include <string>

namespace derive {

/// A name split as mathematics writes it: a base and one subscript.
struct NameParts {
    std::string base, subscript;
};

/// The one splitter of names into base and subscript (as SymPy's split_super_sub, without
/// superscripts): the first underscore that is neither first nor last splits (m_pole_tip ->
/// m, pole_tip; theta_1 -> theta, 1); otherwise trailing digits are the subscript (theta1 ->
/// theta, 1; dtheta0 -> dtheta, 0); the base keeps at least one character.
NameParts split_name(const std::string& name);

/// A Greek letter by its TeX name; `letter` is its UTF-8 character.
struct GreekLetter {
    const char* name;
    const char* letter;
    bool capital;
};

/// The Greek letter `word` names (theta -> θ, Omega -> Ω), or nullptr. The table holds the
/// letters TeX has commands for: 23 small (omicron is Latin o) and 11 capitals (the others
/// look like Latin ones).
const GreekLetter* greek_letter(const std::string& word);

/// A name as TeX math: theta1 -> \theta_{1}, theta_1 -> \theta_{1}, g_0 -> g_{0},
/// x_cart -> x_{\mathrm{cart}}, m_pole_tip -> m_{\mathrm{pole\_tip}} (one subscript: TeX
/// allows no double ones), m_theta -> m_{\theta}; `dots` (1, 2) puts \dot or \ddot over the base.
std::string tex_symbol(const std::string& name, int dots = 0);

/// A name as MathML: theta1 -> θ with subscript 1, I_o -> I with subscript o; a base of several
/// Latin letters is upright. `accent` (a dot, two dots) goes over the base, under the subscript,
/// as θ̇₁ is written.
std::string mathml_symbol(const std::string& name, const std::string& accent = "");

/// Text with & < > " escaped for HTML and MathML.
std::string html_text(const std::string& text);

/// Text for LaTeX's text mode: the ten special characters escaped (furuta_paper -> furuta\_paper),
/// Latin-1 letters kept (inputenc), Greek letters as math, other non-ASCII characters as '?'.
std::string latex_text(const std::string& text);

}  // namespace derive
