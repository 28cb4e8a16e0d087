// The paper's forward dynamics written by hand, as tightly as we could: the baseline that
// the generated code is measured against. Eq. (35) solved for ddq with Cramer's rule.
#pragma once

#include <cmath>

namespace hand_written {

/// Parameter combinations, computed once per parameter set (not per call).
struct Constants {
    double a, b, c, d, e, mgl;  // I0 + m L0², m l², m L0 l, I1 + m l², 2 m l², m g l
    template <class P>
    explicit Constants(const P& p)
        : a(p.I0 + p.m1 * p.L0 * p.L0),
          b(p.m1 * p.l1 * p.l1),
          c(p.m1 * p.L0 * p.l1),
          d(p.I1 + p.m1 * p.l1 * p.l1),
          e(2 * p.m1 * p.l1 * p.l1),
          mgl(p.m1 * p.g * p.l1) {}
};

/// One sincos and 25 floating-point operations.
inline void forward_dynamics(const Constants& k, const double* q, const double* dq, const double* u, double* ddq) {
    const double s = std::sin(q[1]), co = std::cos(q[1]);  // one sincos after optimization
    const double m00 = k.a + k.b * s * s, m01 = k.c * co;
    const double b0 = u[0] + s * dq[1] * (k.c * dq[1] - k.e * co * dq[0]);
    const double b1 = s * (k.b * co * dq[0] * dq[0] + k.mgl);
    const double inv = 1 / (m00 * k.d - m01 * m01);
    ddq[0] = (k.d * b0 - m01 * b1) * inv;
    ddq[1] = (m00 * b1 - m01 * b0) * inv;
}

/// The same with the constants recomputed at every call, from the generated Params: what a
/// hand-written function with the generated code's interface costs.
template <class P>
inline void forward_dynamics_from_params(const P& p, const double* q, const double* dq, const double* u, double* ddq) {
    forward_dynamics(Constants(p), q, dq, u, ddq);
}

}  // namespace hand_written
