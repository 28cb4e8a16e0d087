// Layout pieces the reports share: units in LaTeX, the HTML page frame, and the model's symbols in TeX and MathML.
#pragma once

#include <string>

#include "model/model.hpp"
#include "symbolic/notation.hpp"
#include "symbolic/printer.hpp"
#include "symbolic/printer_mathml.hpp"

namespace derive {

/// A unit as LaTeX (kg*m^2 -> \ensuremath{\mathrm{kg}\,\mathrm{m}^{2}}); anything else as escaped text.
std::string latex_unit(const std::string& unit);

/// One self-contained HTML page (inline CSS, no script, no network) with `body` in it.
std::string html_page(const std::string& title, const std::string& body);

/// MathML as a displayed formula.
std::string math_block(const std::string& mathml);

/// LaTeX printing of the model's expressions: q̇, q̈ with dots over the coordinate's name.
PrintStyle latex_style(const Model& model);

/// MathML printing of the model's expressions: q̇, q̈ with dots over the coordinate's name.
MathMLPrinter mathml_printer(const Model& model);

}  // namespace derive
