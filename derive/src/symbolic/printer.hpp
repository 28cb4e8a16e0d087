// Printing expressions in a reproducible order, as GiNaC text, LaTeX or C++.
#pragma once

#include <ginac/ginac.h>

#include <functional>
#include <string>

namespace derive {

/// GiNaC orders the operands of sums and products by hash values seeded from addresses that
/// change with every process (ASLR), so its own printing is not reproducible. These printers
/// sort operands by their GiNaC-syntax text instead (numeric factors first, sin/cos last):
/// the same expression prints the same in every process. `c` is `cpp` for C99 and double:
/// bare literals, fabs.
enum class Syntax { ginac, latex, cpp, c };

struct PrintStyle {
    Syntax syntax = Syntax::ginac;
    /// Name of a symbol in the output; by default its GiNaC name (LaTeX: tex_symbol of it).
    std::function<std::string(const GiNaC::symbol&)> symbol_name;
    /// C++ only: the scalar type that wraps every literal, e.g. T(0.5) (C prints 0.5).
    std::string scalar = "T";
};

std::string print_expression(const GiNaC::ex& e, const PrintStyle& style);

/// True when the printers write `sum` negated, its sign moved out: GiNaC gives a sum inside a
/// product or an integer power the sign that its hash order prefers, which changes from
/// process to process; printed, a sum's first term in key order is positive, in every run.
bool prints_negated(const GiNaC::ex& sum);

/// GiNaC syntax; the text parses back to the same expression.
std::string stable_print(const GiNaC::ex& e);
/// LaTeX, each symbol's name written by tex_symbol (notation.hpp).
std::string latex_print(const GiNaC::ex& e);

/// Shortest decimal text that reads back as exactly the double nearest to `v`.
std::string double_literal(double v);

}  // namespace derive
