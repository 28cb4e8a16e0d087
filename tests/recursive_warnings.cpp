// Compiled (not run) by the warning tests: the recursive headers (unrolled and loop forms),
// every function, for T = double, float and a dual number, under -Wall -Wextra -Wshadow
// -Wconversion -Wsign-conversion -Werror.
#include "dual.hpp"
#include "cart_double_pendulum_tree.hpp"
#include "chain_planar_6.hpp"
#include "chain_spatial_12.hpp"

#define DERIVE_INSTANTIATE(NS)                                                                  \
    template <class T>                                                                          \
    void instantiate_##NS() {                                                                   \
        NS::Params<T> p;                                                                        \
        T x[NS::nx] = {}, dx[NS::nx], u[NS::nu > 0 ? NS::nu : 1] = {}, M[NS::nq * NS::nq];       \
        T A[NS::nx * NS::nx], B[NS::nx * (NS::nu > 0 ? NS::nu : 1)], v[NS::nq];                  \
        NS::mass_matrix(p, x, M);                                                               \
        NS::coriolis_matrix(p, x, x + NS::nq, M);                                               \
        NS::gravity(p, x, v);                                                                   \
        NS::forward_dynamics(p, x, x + NS::nq, u, v);                                           \
        NS::inverse_dynamics(p, x, x + NS::nq, x, v);                                           \
        T e = NS::kinetic_energy(p, x, x + NS::nq) + NS::potential_energy(p, x);                \
        static_cast<void>(e);                                                                   \
        NS::rhs(p, x, u, dx);                                                                   \
        NS::rhs_jacobian(p, x, u, A, B);                                                        \
        static_cast<void>(NS::parameter(p, 0));                                                 \
    }

DERIVE_INSTANTIATE(chain_planar_6)
DERIVE_INSTANTIATE(chain_spatial_12)
DERIVE_INSTANTIATE(cart_double_pendulum_tree)

int main() {
    instantiate_chain_planar_6<double>();
    instantiate_chain_planar_6<float>();
    instantiate_chain_planar_6<ad::Dual>();
    instantiate_chain_spatial_12<double>();
    instantiate_chain_spatial_12<float>();
    instantiate_chain_spatial_12<ad::Dual>();
    instantiate_cart_double_pendulum_tree<double>();
    instantiate_cart_double_pendulum_tree<float>();
    instantiate_cart_double_pendulum_tree<ad::Dual>();
}
