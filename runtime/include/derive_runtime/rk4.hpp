// Fixed-step classical Runge–Kutta 4 over a generated model: header-only, no allocation,
// no SUNDIALS, for embedded use. `Api` is a struct made by DERIVE_API(ns).
#pragma once

namespace derive_runtime {

/// One step x ← x + h·Φ(x, u): u is held constant over the step (so a step must not cross
/// an input discontinuity). 4 evaluations of Api::rhs.
template <class Api, class T>
inline void rk4_step(const typename Api::template Params<T>& p, T* x, const T* u, T h) noexcept {
    constexpr int n = Api::nx;
    T k1[n], k2[n], k3[n], k4[n], y[n];
    Api::rhs(p, x, u, k1);
    for (int i = 0; i < n; ++i) y[i] = x[i] + h / T(2) * k1[i];
    Api::rhs(p, y, u, k2);
    for (int i = 0; i < n; ++i) y[i] = x[i] + h / T(2) * k2[i];
    Api::rhs(p, y, u, k3);
    for (int i = 0; i < n; ++i) y[i] = x[i] + h * k3[i];
    Api::rhs(p, y, u, k4);
    for (int i = 0; i < n; ++i) x[i] += h / T(6) * (k1[i] + T(2) * k2[i] + T(2) * k3[i] + k4[i]);
}

}  // namespace derive_runtime
