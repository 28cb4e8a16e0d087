// Coordinate singularities: values of one coordinate at which the mass matrix loses rank
// whatever the other coordinates are (a spherical pendulum's pole, polar coordinates at r = 0).
// There forward dynamics divides by zero; the structural checks, at random states, never land
// on such a value exactly.
#pragma once

#include <Eigen/Dense>
#include <ginac/ginac.h>

#include <functional>
#include <string>
#include <vector>

#include "base/diagnostics.hpp"
#include "model/model.hpp"

namespace derive {

/// M(q) [nq × nq] in double precision, with the model's parameter values.
using MassMatrixAt = std::function<Eigen::MatrixXd(const Eigen::VectorXd& q)>;

/// M from its symbolic entries (the Lagrangian derivation).
MassMatrixAt symbolic_mass_matrix(const Model& model, const GiNaC::matrix& M);
/// M from the composite-rigid-body program (tree-form models).
MassMatrixAt recursive_mass_matrix(const Model& model);

struct CoordinateSingularity {
    std::size_t coordinate;
    std::string value;  // "0", "pi/2", "pi" or "-pi/2"
};

/// The zeros of sin and cos (0, ±π/2, π) of each coordinate at which M is singular at every
/// one of a few seeded states of the other coordinates.
std::vector<CoordinateSingularity> coordinate_singularities(const Model& model, const MassMatrixAt& mass_matrix);

/// A warning for each singularity, at its coordinate's declaration.
std::vector<Diagnostic> singularity_warnings(const Model& model, const MassMatrixAt& mass_matrix);

}  // namespace derive
