// The tree factorization's walks (recursive/ltdl.hpp) on numbers: M = Lᵀ D L recovered, solves, counts.
#include <doctest/doctest.h>

#include <cmath>
#include <random>
#include <vector>

#include "recursive/ltdl.hpp"

using derive::CoordinateTree;

namespace {

using Matrix = std::vector<std::vector<double>>;

bool is_ancestor(const CoordinateTree& t, int i, int k) {
    for (int j = t.parent[static_cast<std::size_t>(k)]; j >= 0; j = t.parent[static_cast<std::size_t>(j)])
        if (j == i) return true;
    return false;
}

// The walk's steps on doubles, as the program form makes them on expressions.
struct Factor {
    Matrix A;
    std::vector<double> inv_d;
    double a = 0;
    void pivot(int k) { inv_d[static_cast<std::size_t>(k)] = 1 / A[static_cast<std::size_t>(k)][static_cast<std::size_t>(k)]; }
    bool ratio(int k, int i) {
        a = A[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)] * inv_d[static_cast<std::size_t>(k)];
        return true;
    }
    void update(int i, int j, int k) {
        A[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)] -= a * A[static_cast<std::size_t>(k)][static_cast<std::size_t>(j)];
    }
    void store(int k, int i) { A[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)] = a; }
};

struct Solve {
    const Factor& F;
    std::vector<double> y;
    double L(int k, int i) const { return F.A[static_cast<std::size_t>(k)][static_cast<std::size_t>(i)]; }
    void back(int i, int k) { y[static_cast<std::size_t>(i)] -= L(k, i) * y[static_cast<std::size_t>(k)]; }
    void scale(int k) { y[static_cast<std::size_t>(k)] *= F.inv_d[static_cast<std::size_t>(k)]; }
    void forward(int k, int i) { y[static_cast<std::size_t>(k)] -= L(k, i) * y[static_cast<std::size_t>(i)]; }
};

}  // namespace

TEST_CASE("the walks factor M = L^T D L along a branched tree and solve with it") {
    // Positions 0..5: 0 the root, 1 → 2 one branch, 3 → 4 and 3 → 5 another.
    CoordinateTree tree{{0, 1, 2, 3, 4, 5}, {-1, 0, 1, 0, 3, 3}};
    const std::size_t n = tree.order.size();
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> entry(-1, 1), pivot(1, 2);
    // A factor with the tree's sparsity, and the M it makes: M is zero between unrelated positions.
    Matrix L(n, std::vector<double>(n, 0)), M(n, std::vector<double>(n, 0));
    std::vector<double> d(n);
    for (std::size_t k = 0; k < n; ++k) {
        L[k][k] = 1;
        d[k] = pivot(rng);
        for (std::size_t i = 0; i < k; ++i)
            if (is_ancestor(tree, static_cast<int>(i), static_cast<int>(k))) L[k][i] = entry(rng);
    }
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t j = 0; j < n; ++j)
            for (std::size_t k = 0; k < n; ++k) M[i][j] += L[k][i] * d[k] * L[k][j];
    CHECK(M[2][4] == 0);  // unrelated positions

    Factor F{M, std::vector<double>(n), 0};
    derive::ltdl_factor_walk(tree, F);
    // Tolerance: a dozen operations on entries of order one with pivots >= 1, each rounding by 1e-16.
    for (std::size_t k = 0; k < n; ++k) {
        CHECK(std::fabs(F.inv_d[k] * d[k] - 1) < 1e-13);
        for (std::size_t i = 0; i < k; ++i)
            if (is_ancestor(tree, static_cast<int>(i), static_cast<int>(k))) CHECK(std::fabs(F.A[k][i] - L[k][i]) < 1e-13);
    }

    std::vector<double> b(n);
    for (double& x : b) x = entry(rng);
    Solve S{F, b};
    derive::ltdl_solve_walk(tree, S);
    for (std::size_t i = 0; i < n; ++i) {
        double r = -b[i];
        for (std::size_t j = 0; j < n; ++j) r += M[i][j] * S.y[j];
        CHECK(std::fabs(r) < 1e-12);  // the same rounding, through M's entries of order a few
    }
}

TEST_CASE("the walks' operation counts are those of the dense loops on a chain") {
    const int n = 7;
    CoordinateTree chain;
    for (int k = 0; k < n; ++k) {
        chain.order.push_back(k);
        chain.parent.push_back(k - 1);
    }
    derive::LtdlOperations ops = derive::ltdl_operations(chain);
    // Row k of a chain has k ancestors i, each 1 multiplication plus i + 1 multiply-adds.
    long ratio = 0, updates = 0;
    for (int k = 0; k < n; ++k)
        for (int i = 0; i < k; ++i) {
            ratio += 1;
            updates += i + 1;
        }
    CHECK(ops.factor_divisions == n);
    CHECK(ops.factor_multiplications == ratio + updates);
    CHECK(ops.factor_additions == updates);
    CHECK(ops.solve_multiplications == n * (n - 1) + n);
    CHECK(ops.solve_additions == n * (n - 1));
}
