// Lagrangian mechanics of a Model: kinematics, energies, Euler–Lagrange, M, C, G. Pure functions.
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <map>
#include <string>
#include <vector>

#include "model/model.hpp"
#include "symbolic/trig_canonical.hpp"

namespace derive {

/// Kinematics and energies of one body, all in canonical form.
struct BodyMechanics {
    std::string name;
    std::array<GiNaC::ex, 3> position{0, 0, 0};  // centre of mass (eqs. 11–13)
    std::array<GiNaC::ex, 3> velocity{0, 0, 0};  // its time derivative (eqs. 17–19)
    GiNaC::ex v2 = 0;                            // |v|² (eq. 24)
    std::array<GiNaC::ex, 3> omega{0, 0, 0};     // angular velocity in body axes (tensor form)
    GiNaC::ex K = 0;                             // kinetic energy (eqs. 5, 6)
    GiNaC::ex U = 0;                             // potential energy (eq. 9, or from gravity)
};

/// Everything derived from a model. Vectors are n×1 matrices.
struct Mechanics {
    std::vector<BodyMechanics> bodies;
    GiNaC::ex K, U, L;                     // eqs. (7), (10), (29)
    GiNaC::matrix euler_lagrange;          // d/dt ∂L/∂q̇ − ∂L/∂q, eqs. (30)–(33) left sides
    GiNaC::matrix Q;                       // generalized forces (right sides): Q = Qu + Qd
    GiNaC::matrix Qu, Qd;                  // of the inputs (their maps), and dissipative
    GiNaC::matrix M, C, G;                 // eq. (34): M q̈ + C q̇ + G = Q
    GiNaC::matrix h;                       // bias C q̇ + G, the Euler–Lagrange left side at q̈ = 0
};

/// d/dt of an expression in (q, q̇) by the chain rule: Σ ∂e/∂qᵢ q̇ᵢ + ∂e/∂q̇ᵢ q̈ᵢ.
GiNaC::ex time_derivative(const Model& model, const GiNaC::ex& e);

/// The trigonometric canonical form over the model's coordinates.
TrigCanonical trig_canonical_for(const Model& model);

/// Derives every quantity of `model`. The Coriolis matrix is the Christoffel one,
/// C_kj = Σᵢ ½(∂M_kj/∂qᵢ + ∂M_ki/∂q_j − ∂M_ij/∂q_k) q̇ᵢ, which makes Ṁ − 2C skew-symmetric.
/// Tree-form models are first multiplied out into world form (world_form(), bounded by
/// `max_terms`).
/// `max_seconds` (0: none) bounds the symbolic work: past it, an InputError says so.
Mechanics derive_mechanics(const Model& model, std::size_t max_terms = 2000, double max_seconds = 0);
/// The derivation proper, for a model whose bodies have world positions and rotations.
Mechanics derive_mechanics_of_world_form(const Model& model, double max_seconds = 0);

/// Named derived quantities, as the paper file refers to them: K, U, L, M, C, G, Q, h,
/// Qu, Qd (the inputs' and the dissipative parts of Q), K_<body>, U_<body>, x_/y_/z_<body>, vx_/vy_/vz_<body>, v2_<body>, p_<body>, v_<body>,
/// omega_<body>, eom_<coordinate> (Euler–Lagrange left side minus its generalized force)
/// and eom (all of them). Scalars are 1×1 matrices.
std::map<std::string, GiNaC::matrix> named_quantities(const Model& model, const Mechanics& mech);

}  // namespace derive
