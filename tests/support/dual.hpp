// A minimal forward-mode automatic-differentiation scalar: enough to prove that generated code
// works with a user's AD type (found by ADL for sin, cos, sqrt, pow).
#pragma once

#include <cmath>

namespace ad {

struct Dual {
    double v = 0, d = 0;  // value and derivative
    Dual() = default;
    explicit Dual(double value, double derivative = 0) : v(value), d(derivative) {}
};

inline Dual operator+(Dual a, Dual b) { return Dual(a.v + b.v, a.d + b.d); }
inline Dual operator-(Dual a, Dual b) { return Dual(a.v - b.v, a.d - b.d); }
inline Dual operator-(Dual a) { return Dual(-a.v, -a.d); }
inline Dual operator*(Dual a, Dual b) { return Dual(a.v * b.v, a.d * b.v + a.v * b.d); }
inline Dual operator/(Dual a, Dual b) { return Dual(a.v / b.v, (a.d * b.v - a.v * b.d) / (b.v * b.v)); }
inline Dual sin(Dual a) { return Dual(std::sin(a.v), std::cos(a.v) * a.d); }
inline Dual cos(Dual a) { return Dual(std::cos(a.v), -std::sin(a.v) * a.d); }
inline Dual tan(Dual a) { return Dual(std::tan(a.v), a.d / (std::cos(a.v) * std::cos(a.v))); }
inline Dual sqrt(Dual a) { return Dual(std::sqrt(a.v), a.d / (2 * std::sqrt(a.v))); }
// Non-integer powers: the smoothed Coulomb friction's Jacobian has (v^2 + eps^2)^(-3/2).
inline Dual pow(Dual a, Dual b) {
    const double p = std::pow(a.v, b.v);
    return Dual(p, b.v * std::pow(a.v, b.v - 1) * a.d + (b.d != 0 ? p * std::log(a.v) * b.d : 0));
}

}  // namespace ad
