// The headers generated from URDF files use every function for float and double: compiled with
// -fsyntax-only under -Wall -Wextra -Wshadow -Wconversion -Wsign-conversion -Werror (g++, clang++).
#include "kr5.hpp"
#include "urdf_features.hpp"
#include "wam.hpp"

#define DERIVE_USE_ALL(NS)                                                                   \
    template <class T>                                                                       \
    T use_all_##NS() {                                                                       \
        NS::Params<T> p;                                                                     \
        T x[NS::nx] = {}, u[NS::nu] = {}, v[NS::nq] = {}, M[NS::nq * NS::nq] = {};           \
        T A[NS::nx * NS::nx] = {}, B[NS::nx * NS::nu] = {}, dx[NS::nx] = {};                \
        NS::mass_matrix(p, x, M);                                                            \
        NS::coriolis_matrix(p, x, x + NS::nq, M);                                            \
        NS::gravity(p, x, v);                                                                \
        NS::forward_dynamics(p, x, x + NS::nq, u, v);                                        \
        NS::inverse_dynamics(p, x, x + NS::nq, v, v);                                        \
        NS::rhs(p, x, u, dx);                                                                \
        NS::rhs_jacobian(p, x, u, A, B);                                                     \
        return NS::kinetic_energy(p, x, x + NS::nq) + NS::potential_energy(p, x) + *NS::parameter(p, 0); \
    }                                                                                        \
    template float use_all_##NS<float>();                                                    \
    template double use_all_##NS<double>();

DERIVE_USE_ALL(kr5)
DERIVE_USE_ALL(wam)
DERIVE_USE_ALL(urdf_features)
