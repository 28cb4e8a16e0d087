// Structural checks of derived mechanics: the identities every Lagrangian system obeys.
#pragma once

#include <string>
#include <vector>

#include "mechanics/mechanics.hpp"

namespace derive {

struct CheckResult {
    std::string name;
    bool passed = false;
    std::string detail;  // why it failed, or what was sampled
};

/// Number of seeded random states at which M is tested for positive definiteness.
inline constexpr int structural_check_samples = 64;

/// Runs: M symmetric; M depends on q only; M positive definite at sampled states with the
/// model's parameter values; Ṁ − 2C skew-symmetric; C(q, 0) = 0; h(q, 0) = G = ∂U/∂q;
/// M q̈ + C q̇ + G − Q equal to the Euler–Lagrange residual. Symbolic checks are exact
/// (canonical form); the definiteness check is numeric (Cholesky). A model with dissipation
/// also gets dissipation_check().
std::vector<CheckResult> structural_checks(const Model& model, const Mechanics& mech);

/// The dissipative forces only remove energy: Q_d · q̇ ≤ 0 at seeded states (numeric).
CheckResult dissipation_check(const Model& model);

/// Time derivative of a matrix of expressions in (q, q̇).
GiNaC::matrix time_derivative(const Model& model, const GiNaC::matrix& m);

/// True when M is numerically positive definite at every sampled state; otherwise
/// `where` describes the first failing state and `pivot` (if given) is the Cholesky pivot that
/// failed: the coordinate whose direction the earlier ones leave without inertia.
bool mass_matrix_positive_definite(const Model& model, const GiNaC::matrix& M, std::string& where,
                                   unsigned* pivot = nullptr);

}  // namespace derive
