// Rotations and joint transforms of a model's bodies, as symbolic matrices.
#pragma once

#include <ginac/ginac.h>

#include <array>
#include <vector>

#include "model/model.hpp"

namespace derive {

/// Rotation by `angle` about the x, y or z axis (`axis` 'x', 'y' or 'z').
GiNaC::matrix elementary_rotation(char axis, const GiNaC::ex& angle);

/// Rotation matrix (world from body) of a product of elementary rotations.
GiNaC::matrix rotation_matrix(const std::vector<ElementaryRotation>& factors);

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

}  // namespace derive
