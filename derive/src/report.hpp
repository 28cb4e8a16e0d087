// Human-readable report of a derivation: text, LaTeX or Markdown.
#pragma once

#include <string>

#include "mechanics.hpp"
#include "paper.hpp"

namespace derive {

enum class ReportFormat { text, latex, markdown };

/// K, U, L, the equations of motion, M, C and G of `model`, in the shortest canonical form.
/// With a paper, each quantity cites the paper's equation numbers that state it.
std::string equations_report(const Model& model, const Mechanics& mech, const Paper* paper, ReportFormat format);

}  // namespace derive
