// Compiled (not run) by the warning tests of compile/tests.cmake: the headers of models with
// dissipation and input maps (both formulations, the loop forms, furuta_rig), every function, for
// T = double, float and a dual number, under -Wall -Wextra -Wshadow -Wconversion -Werror.
#include "chain_planar_9_driven.hpp"
#include "damped_pendulum.hpp"
#include "damped_pendulum_tree.hpp"
#include "dual.hpp"
#include "furuta_rig.hpp"
#include "geared_double_pendulum.hpp"
#include "instantiate_generated.hpp"

DERIVE_INSTANTIATE(damped_pendulum)
DERIVE_INSTANTIATE(damped_pendulum_tree)
DERIVE_INSTANTIATE(geared_double_pendulum)
DERIVE_INSTANTIATE(chain_planar_9_driven)
DERIVE_INSTANTIATE(furuta_rig)

int main() {
    instantiate_damped_pendulum<double>();
    instantiate_damped_pendulum<float>();
    instantiate_damped_pendulum<ad::Dual>();
    instantiate_damped_pendulum_tree<double>();
    instantiate_damped_pendulum_tree<float>();
    instantiate_damped_pendulum_tree<ad::Dual>();
    instantiate_geared_double_pendulum<double>();
    instantiate_geared_double_pendulum<float>();
    instantiate_chain_planar_9_driven<double>();
    instantiate_chain_planar_9_driven<float>();
    instantiate_furuta_rig<double>();
    instantiate_furuta_rig<float>();
    instantiate_furuta_rig<ad::Dual>();
}
