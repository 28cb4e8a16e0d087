// Compiled (not run) by the warning tests: every generated header (checked-in models and the
// test models, whose energies miss some arguments: slider's K has no q), every function, for
// T = double, float and a dual number, under -Wall -Wextra -Wshadow -Wconversion -Werror.
#include "cart_double_pendulum.hpp"
#include "dual.hpp"
#include "furuta_full.hpp"
#include "furuta_paper.hpp"
#include "slider.hpp"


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

DERIVE_INSTANTIATE(furuta_paper)
DERIVE_INSTANTIATE(furuta_full)
DERIVE_INSTANTIATE(cart_double_pendulum)
DERIVE_INSTANTIATE(slider)

int main() {
    instantiate_furuta_paper<double>();
    instantiate_furuta_paper<float>();
    instantiate_furuta_paper<ad::Dual>();
    instantiate_furuta_full<double>();
    instantiate_furuta_full<float>();
    instantiate_furuta_full<ad::Dual>();
    instantiate_cart_double_pendulum<double>();
    instantiate_cart_double_pendulum<float>();
    instantiate_slider<double>();
    instantiate_slider<float>();
    instantiate_slider<ad::Dual>();
}
