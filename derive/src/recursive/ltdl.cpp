// The walks of the tree factorization M = Lᵀ D L, and their operation counts.
#include "recursive/ltdl.hpp"

#include <algorithm>

namespace derive {

std::vector<int> ancestors(const CoordinateTree& tree, int k) {
    std::vector<int> up;
    for (int i = tree.parent[static_cast<std::size_t>(k)]; i >= 0; i = tree.parent[static_cast<std::size_t>(i)]) up.push_back(i);
    std::reverse(up.begin(), up.end());
    return up;
}

LtdlOperations ltdl_operations(const CoordinateTree& tree) {
    struct Count {
        LtdlOperations ops;
        void pivot(int) { ++ops.factor_divisions; }
        bool ratio(int, int) {
            ++ops.factor_multiplications;
            return true;
        }
        void update(int, int, int) {
            ++ops.factor_multiplications;
            ++ops.factor_additions;
        }
        void store(int, int) {}
        void back(int, int) {
            ++ops.solve_multiplications;
            ++ops.solve_additions;
        }
        void scale(int) { ++ops.solve_multiplications; }
        void forward(int, int) {
            ++ops.solve_multiplications;
            ++ops.solve_additions;
        }
    } count;
    ltdl_factor_walk(tree, count);
    ltdl_solve_walk(tree, count);
    return count.ops;
}

}  // namespace derive
