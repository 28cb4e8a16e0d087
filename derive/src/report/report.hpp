// Human-readable reports: the derivation as text, LaTeX, Markdown or HTML, and the paper check as HTML.
#pragma once

#include <string>

#include "mechanics/mechanics.hpp"
#include "io/paper.hpp"
#include "checks/paper_diff.hpp"
#include "checks/structural_checks.hpp"

namespace derive {

enum class ReportFormat { text, latex, markdown, html };

/// K, U, L, the equations of motion, M, C and G of `model`, in the shortest canonical form.
/// With a paper, each quantity cites the paper's equation numbers that state it.
std::string equations_report(const Model& model, const Mechanics& mech, const Paper* paper, ReportFormat format);

/// The paper check as one self-contained HTML page (inline CSS, no script, no network): the
/// status table, every checked equation as printed and as derived side by side in MathML with
/// the terms found on one side only highlighted, the equations not checked, and the structural
/// checks.
std::string check_report_html(const Model& model, const Paper& paper, const PaperDiff& diff, const std::vector<CheckResult>& checks);

/// Text with & < > " escaped for HTML.
std::string html_text(const std::string& text);

/// Text for LaTeX's text mode: the ten special characters escaped (furuta_paper -> furuta\_paper),
/// Latin-1 letters kept (inputenc), Greek letters as math, other non-ASCII characters as '?'.
std::string latex_text(const std::string& text);

/// A unit as LaTeX (kg*m^2 -> \ensuremath{\mathrm{kg}\,\mathrm{m}^{2}}); anything else as escaped text.
std::string latex_unit(const std::string& unit);

}  // namespace derive
