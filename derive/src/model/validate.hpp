// Physical validity and units of a model, from the model alone: every reader (TOML, URDF) ends here.
#pragma once

#include <ginac/ginac.h>

#include <string>

#include "base/diagnostics.hpp"
#include "model/model.hpp"

namespace derive {

/// Completes and checks a model as read: a coordinate a joint moves takes the joint's unit
/// (rad or m) when it gives none, a unit-force input the generalized force's unit; then every
/// field against the dimension its place in the mechanics gives it (docs/model-files.md,
/// "Units"), and physical validity (positive masses and lengths, inertia tensors symmetric,
/// positive semi-definite and obeying the triangle inequality, constants that do not depend on
/// the state, damping and friction that are not negative, dissipation that removes energy,
/// every world-form coordinate used). Every problem is an InputError at the position the model
/// keeps for the value (Body::mass_pos, ...).
void validate(Model& model);

/// True if `e` holds a coordinate, a velocity, an acceleration or an input of `model`.
bool depends_on_state(const Model& model, const GiNaC::ex& e);

/// `e` at the parameters' values; an InputError at `pos` naming `what` unless it is a finite
/// real number.
double constant_value(const Model& model, const GiNaC::ex& e, const SourcePos& pos, const std::string& what);

}  // namespace derive
