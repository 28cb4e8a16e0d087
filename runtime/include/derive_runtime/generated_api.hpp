// DERIVE_API(ns): a struct ns_api whose static members forward to a generated namespace, so
// that templates (the runtime's GeneratedModel, RK4, the tests) can take a model as a type.
#pragma once

#define DERIVE_API(NS)                                                                                    \
    struct NS##_api {                                                                                          \
        static constexpr int nq = NS::nq, nu = NS::nu, nx = NS::nx, np = NS::np;                               \
        static constexpr const char* name = #NS;                                                               \
        template <class T>                                                                                     \
        using Params = NS::Params<T>;                                                                          \
        static const char* parameter_name(int i) { return NS::parameter_names[i]; }                            \
        static const char* coordinate_name(int i) { return NS::coordinate_names[i]; }                          \
        static const char* input_name(int i) { return NS::input_names[i]; }                                    \
        template <class T>                                                                                     \
        static T* parameter(Params<T>& p, int i) { return NS::parameter(p, i); }                               \
        template <class T>                                                                                     \
        static void mass_matrix(const Params<T>& p, const T* q, T* M) { NS::mass_matrix(p, q, M); }            \
        template <class T>                                                                                     \
        static void coriolis_matrix(const Params<T>& p, const T* q, const T* dq, T* C) {                       \
            NS::coriolis_matrix(p, q, dq, C);                                                                  \
        }                                                                                                      \
        template <class T>                                                                                     \
        static void gravity(const Params<T>& p, const T* q, T* G) { NS::gravity(p, q, G); }                    \
        template <class T>                                                                                     \
        static void forward_dynamics(const Params<T>& p, const T* q, const T* dq, const T* u, T* ddq) {       \
            NS::forward_dynamics(p, q, dq, u, ddq);                                                            \
        }                                                                                                      \
        template <class T>                                                                                     \
        static void inverse_dynamics(const Params<T>& p, const T* q, const T* dq, const T* ddq, T* Q) {       \
            NS::inverse_dynamics(p, q, dq, ddq, Q);                                                            \
        }                                                                                                      \
        template <class T>                                                                                     \
        static void dissipative_forces(const Params<T>& p, const T* q, const T* dq, T* Qd) {                   \
            NS::dissipative_forces(p, q, dq, Qd);                                                              \
        }                                                                                                      \
        template <class T>                                                                                     \
        static T kinetic_energy(const Params<T>& p, const T* q, const T* dq) { return NS::kinetic_energy(p, q, dq); } \
        template <class T>                                                                                     \
        static T potential_energy(const Params<T>& p, const T* q) { return NS::potential_energy(p, q); }      \
        template <class T>                                                                                     \
        static void rhs(const Params<T>& p, const T* x, const T* u, T* dx) { NS::rhs(p, x, u, dx); }           \
        template <class T>                                                                                     \
        static void rhs_jacobian(const Params<T>& p, const T* x, const T* u, T* A, T* B) {                     \
            NS::rhs_jacobian(p, x, u, A, B);                                                                   \
        }                                                                                                      \
    }
