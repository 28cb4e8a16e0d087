// Compiled (not run) by the warning tests: the headers of its new models (polar
// point mass and spherical pendulum: rhs_jacobian declared an unused x_i) and of the compile
// corpus (every function and operator the parser accepts), every function, for T = double,
// float (and a dual number where its functions have one), under -Wall -Wextra -Wshadow -Wconversion -Wsign-conversion -Werror.
#include "bead_on_curve.hpp"
#include "corpus_functions.hpp"
#include "corpus_operators.hpp"
#include "dual.hpp"
#include "instantiate_generated.hpp"
#include "polar_point_mass.hpp"
#include "slider_crank.hpp"
#include "spherical_pendulum.hpp"
#include "spring_pendulum.hpp"

DERIVE_INSTANTIATE(bead_on_curve)
DERIVE_INSTANTIATE(corpus_functions)
DERIVE_INSTANTIATE(corpus_operators)
DERIVE_INSTANTIATE(polar_point_mass)
DERIVE_INSTANTIATE(slider_crank)
DERIVE_INSTANTIATE(spherical_pendulum)
DERIVE_INSTANTIATE(spring_pendulum)

int main() {
    instantiate_bead_on_curve<double>();
    instantiate_bead_on_curve<float>();
    instantiate_corpus_functions<double>();
    instantiate_corpus_functions<float>();
    instantiate_corpus_operators<double>();
    instantiate_corpus_operators<float>();
    instantiate_polar_point_mass<double>();
    instantiate_polar_point_mass<ad::Dual>();
    instantiate_slider_crank<double>();
    instantiate_slider_crank<float>();
    instantiate_spherical_pendulum<double>();
    instantiate_spherical_pendulum<ad::Dual>();
    instantiate_spring_pendulum<double>();
    instantiate_spring_pendulum<float>();
}
