// The factorization M = Lᵀ D L along a coordinate tree (Featherstone's LTDL), as the one walk
// that its program form (recursive_dynamics.cpp) follows and its loop form counts.
#pragma once

#include <vector>

namespace derive {

/// Coordinates in tree order (parents first) and, for each position, the position of the
/// nearest moving ancestor (−1 at a root): the sparsity of L in M = Lᵀ D L.
struct CoordinateTree {
    std::vector<int> order, parent;
};

/// Positions of the ancestors of position k, root first.
std::vector<int> ancestors(const CoordinateTree& tree, int k);

/// Visits the steps of M = Lᵀ D L in tree positions (M[order[a]][order[b]] at a, b), from the
/// leaves up, so that a branched tree makes no fill-in; L is unit lower triangular, its
/// nonzeros at (k, i) for the ancestors i of k:
///   for k = n−1 … 0:  step.pivot(k)                      1/D_k = 1 / A_kk
///     for each ancestor i of k, nearest first:
///       if step.ratio(k, i):                             a = A_ki / D_k (false: A_ki is zero)
///         for each ancestor-or-self j of i, root first: step.update(i, j, k)   A_ij −= a A_kj
///         step.store(k, i)                               L_ki = a
template <class Step>
void ltdl_factor_walk(const CoordinateTree& tree, Step& step) {
    for (int k = static_cast<int>(tree.order.size()) - 1; k >= 0; --k) {
        step.pivot(k);
        std::vector<int> up = ancestors(tree, k);
        for (auto i = up.rbegin(); i != up.rend(); ++i) {
            if (!step.ratio(k, *i)) continue;
            std::vector<int> js = ancestors(tree, *i);
            js.push_back(*i);
            for (int j : js) step.update(*i, j, k);
            step.store(k, *i);
        }
    }
}

/// Visits the steps of x = M⁻¹ b from the factor, in tree positions: y = L⁻ᵀ b, y = D⁻¹ y, x = L⁻¹ y:
///   for k = n−1 … 0, each ancestor i of k, root first:  step.back(i, k)      y_i −= L_ki y_k
///   for k = 0 … n−1:                                    step.scale(k)        y_k /= D_k
///   for k = 0 … n−1, each ancestor i of k, root first:  step.forward(k, i)   y_k −= L_ki y_i
template <class Step>
void ltdl_solve_walk(const CoordinateTree& tree, Step& step) {
    const int n = static_cast<int>(tree.order.size());
    for (int k = n - 1; k >= 0; --k)
        for (int i : ancestors(tree, k)) step.back(i, k);
    for (int k = 0; k < n; ++k) step.scale(k);
    for (int k = 0; k < n; ++k)
        for (int i : ancestors(tree, k)) step.forward(k, i);
}

/// Floating-point operations of one factorization and of one solve when no entry is zero:
/// the counts of the loop form, whose loops make exactly these steps.
struct LtdlOperations {
    long factor_divisions = 0, factor_multiplications = 0, factor_additions = 0;
    long solve_multiplications = 0, solve_additions = 0;
};
LtdlOperations ltdl_operations(const CoordinateTree& tree);

}  // namespace derive
