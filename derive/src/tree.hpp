// Tree-form bodies in world form: the kinematic tree multiplied out, for the Lagrangian formulation.
#pragma once

#include <cstddef>

#include "model.hpp"

namespace derive {

/// Terms an expanded world-frame entry may have before the Lagrangian formulation of a tree
/// is refused (every later stage squares them): the default of --max-terms.
inline constexpr std::size_t default_max_terms = 2000;

/// Joint transform of a tree body: parent from body (rotation) and the body's origin in its
/// parent's coordinates, in the coordinates and parameters of the model.
struct JointTransform {
    GiNaC::matrix R{3, 3};
    std::array<GiNaC::ex, 3> r{0, 0, 0};
};
JointTransform joint_transform(const Model& model, const Body& body);

/// Rotation about the unit vector `axis` given its cosine, sine and 1 − cosine (Rodrigues:
/// c 1 + s [a]× + (1 − c) a aᵀ); the caller decides whether these are expressions or temporaries.
GiNaC::matrix axis_rotation(const std::array<GiNaC::ex, 3>& axis, const GiNaC::ex& c, const GiNaC::ex& s, const GiNaC::ex& one_minus_c);

/// The same model with every tree body's world position of its centre of mass and world
/// rotation filled in (expanded). Throws InputError naming the body when an entry would
/// have more than `max_terms` terms: the symbolic forms grow as 2^depth.
Model world_form(const Model& tree, std::size_t max_terms = default_max_terms);

}  // namespace derive
