// DERIVE_INSTANTIATE(NS): a function template that calls every function of a generated header,
// for the strict-warning compile tests (generated_warnings.cpp, recursive_warnings.cpp).
#pragma once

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
        NS::dissipative_forces(p, x, x + NS::nq, v);                                            \
        T e = NS::kinetic_energy(p, x, x + NS::nq) + NS::potential_energy(p, x);                \
        static_cast<void>(e);                                                                   \
        NS::rhs(p, x, u, dx);                                                                   \
        NS::rhs_jacobian(p, x, u, A, B);                                                        \
        static_cast<void>(NS::parameter(p, 0));                                                 \
    }
