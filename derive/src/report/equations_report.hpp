// The `derive equations` report: K, U, L, the equations of motion, M, C, G and Q as text, Markdown, LaTeX or HTML.
#pragma once

#include <string>

#include "io/paper.hpp"
#include "mechanics/mechanics.hpp"

namespace derive {

enum class ReportFormat { text, latex, markdown, html };

/// K, U, L, the equations of motion, M, C and G of `model`, in the shortest canonical form.
/// With a paper, each quantity cites the paper's equation numbers that state it.
std::string equations_report(const Model& model, const Mechanics& mech, const Paper* paper, ReportFormat format);

}  // namespace derive
