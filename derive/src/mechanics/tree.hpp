// Tree-form bodies in world form: the kinematic tree multiplied out, for the Lagrangian formulation.
#pragma once

#include <cstddef>

#include "model/model.hpp"

namespace derive {

/// Terms an expanded world-frame entry may have before the Lagrangian formulation of a tree
/// is refused (every later stage squares them): the default of --max-terms.
inline constexpr std::size_t default_max_terms = 2000;

/// The same model with every tree body's world position of its centre of mass and world
/// rotation filled in (expanded). Throws InputError naming the body when an entry would
/// have more than `max_terms` terms: the symbolic forms grow as 2^depth.
Model world_form(const Model& tree, std::size_t max_terms = default_max_terms);

}  // namespace derive
