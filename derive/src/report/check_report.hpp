// What `derive check` and `derive diff` print: the paper check as text, JSON or HTML, the structural checks, the model diff.
#pragma once

#include <string>
#include <vector>

#include "checks/model_diff.hpp"
#include "checks/paper_diff.hpp"
#include "checks/structural_checks.hpp"
#include "io/paper.hpp"

namespace derive {

/// One line a check: "  ok     <name>: <detail>" or "  FAILED <name>: <detail>" (no ": " without a detail).
std::string check_lines(const std::vector<CheckResult>& checks);

/// The paper check as text: a line an equation (its status, the aliases it needed), the terms
/// on one side only of those that differ, the counts, then the structural checks.
std::string check_report_text(const PaperDiff& diff, const std::vector<CheckResult>& checks);

/// The paper check as one JSON object; with `checks`, also "structural_checks": [{"check", "passed", "detail"}].
std::string check_report_json(const PaperDiff& diff, const std::vector<CheckResult>* checks = nullptr);

/// The paper check as one self-contained HTML page (inline CSS, no script, no network): the
/// status table, every checked equation as printed and as derived side by side in MathML with
/// the terms found on one side only highlighted, the equations not checked, and the structural
/// checks.
std::string check_report_html(const Model& model, const Paper& paper, const PaperDiff& diff, const std::vector<CheckResult>& checks);

/// `derive diff`: a line a quantity, the terms of one model only of those that differ, the counts.
std::string model_diff_text(const ModelDiff& diff);
/// `derive diff --json`: the same as one JSON object.
std::string model_diff_json(const ModelDiff& diff);

}  // namespace derive
