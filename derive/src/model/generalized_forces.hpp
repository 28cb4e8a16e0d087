// The non-conservative generalized forces of a model: dissipation and input maps.
#pragma once

#include <ginac/ginac.h>

#include <string>
#include <vector>

#include "model/model.hpp"

namespace derive {

/// The smoothed sign of a velocity v over the velocity ε: v/√(v² + ε²). Smooth (C∞), odd,
/// within (−1, 1), slope 1/ε at 0 like tanh(v/ε), and built from sqrt only, so every printer,
/// the program evaluator and the units check read it; the ODE stays smooth for the solvers.
GiNaC::ex smoothed_sign(const GiNaC::ex& v, const GiNaC::ex& epsilon);

/// Q_d(q, q̇) [nq]: per coordinate −b q̇ − Fc q̇/√(q̇² + ε²), and −∂R/∂q̇ of the Rayleigh
/// dissipation function R(q, q̇). In the unit of the coordinate's generalized force
/// (N·m for an angle in rad, N for a length in m).
std::vector<GiNaC::ex> dissipative_forces(const Model& model);

/// Q_u(q, q̇, u) [nq] = Σ_k f_k: the generalized forces of the inputs.
std::vector<GiNaC::ex> input_forces(const Model& model);

/// Q = Q_u + Q_d [nq]: the right side of M q̈ + C q̇ + G = Q.
std::vector<GiNaC::ex> generalized_forces(const Model& model);

/// ∂Q_u/∂u_k [nq] for each input k: free of u, since every input map is affine.
std::vector<std::vector<GiNaC::ex>> input_map(const Model& model);

/// The power of the dissipative forces, Q_d · q̇, at seeded random states (q in [−π, π],
/// q̇ in [−3, 3], the parameters' values): passed when it is ≤ 0 at every one, up to round-off.
struct DissipationPower {
    bool passed = true;
    double largest = 0;  // largest Q_d · q̇ relative to Σ |Q_d,i q̇_i| (0 without dissipation)
    std::string where;   // the state of the largest one
};
DissipationPower dissipation_power(const Model& model, int samples);
/// States sampled by the model reader and the structural checks (as many as for M's definiteness).
inline constexpr int dissipation_samples = 64;

}  // namespace derive
