// Term-by-term comparison of two matrices of expressions in canonical trigonometric form.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "symbolic/expression_text.hpp"
#include "symbolic/trig_canonical.hpp"

namespace derive {

struct TermDiff {
    bool equal = false;
    std::string difference;                 // a − b in the shortest canonical form
    std::vector<std::string> only_in_a, only_in_b;  // terms, prefixed "[i,j] " for matrices
};

/// Compares `a` and `b` (same shape, or the difference says the shapes differ). The term lists
/// come from whichever canonical form (cos or sin reduced) gives the fewer differing terms.
TermDiff compare_terms(const TrigCanonical& trig, const GiNaC::matrix& a, const GiNaC::matrix& b);

}  // namespace derive
