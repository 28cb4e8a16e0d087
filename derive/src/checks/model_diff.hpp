// Term-by-term difference of two models' K, U, L, M, C, G and Q.
#pragma once

#include <string>
#include <vector>

#include "checks/expression_diff.hpp"
#include "mechanics/mechanics.hpp"

namespace derive {

struct QuantityDiff {
    std::string quantity;
    TermDiff terms;      // a against b
    std::string detail;  // e.g. that a difference is a constant
};

struct ModelDiff {
    std::string a, b;  // model names
    std::vector<QuantityDiff> quantities;
    bool any_differs() const;
};

/// Compares the models' derived quantities. Symbols are matched by name: the coordinates must
/// be the same, in the same order; parameters and inputs of the same name are the same symbol,
/// and those of one model only appear as themselves in the difference.
ModelDiff diff_models(const Model& a, const Mechanics& ma, const Model& b, const Mechanics& mb);

}  // namespace derive
