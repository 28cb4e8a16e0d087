// The check of a paper's printed equations against the derivation.
#pragma once

#include <string>
#include <vector>

#include "checks/expression_diff.hpp"
#include "mechanics/mechanics.hpp"
#include "io/paper.hpp"
#include "checks/structural_checks.hpp"

namespace derive {

enum class DiffStatus { match, equivalent, differs };
const char* to_string(DiffStatus s);

struct EquationDiff {
    std::string number, quantity;
    DiffStatus status = DiffStatus::differs;
    TermDiff terms;                          // printed (a) against derived (b)
    std::string detail;                      // e.g. why a Coriolis matrix is equivalent
    std::vector<std::string> notation_used;  // aliases the transcription needed
};

struct PaperDiff {
    std::string model, paper;
    std::vector<EquationDiff> equations;
    std::vector<PaperSkipped> not_checked;
    bool any_differs() const;
};

/// Compares each transcribed equation with the quantity it claims. A printed Coriolis matrix
/// (quantity "C") that is not the Christoffel one is `equivalent` when C(q, q̇) q̇ agrees;
/// the detail then says whether it keeps Ṁ − 2C skew-symmetric.
PaperDiff diff_against_paper(const Model& model, const Mechanics& mech, const Paper& paper);

}  // namespace derive
