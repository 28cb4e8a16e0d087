// Compiled (not run) by the warning tests: every generated header (checked-in models and the
// test models, whose energies miss some arguments: slider's K has no q), every function, for
// T = double, float and a dual number, under -Wall -Wextra -Wshadow -Wconversion -Werror.
#include "cart_double_pendulum.hpp"
#include "dual.hpp"
#include "furuta_full.hpp"
#include "furuta_paper.hpp"
#include "header_words.hpp"
#include "instantiate_generated.hpp"
#include "slider.hpp"

DERIVE_INSTANTIATE(furuta_paper)
DERIVE_INSTANTIATE(furuta_full)
DERIVE_INSTANTIATE(cart_double_pendulum)
DERIVE_INSTANTIATE(slider)
DERIVE_INSTANTIATE(header_words)  // parameters named p, q, M, nq, t0_0, ...

int main() {
    instantiate_furuta_paper<double>();
    instantiate_furuta_paper<float>();
    instantiate_furuta_paper<ad::Dual>();
    instantiate_furuta_full<double>();
    instantiate_furuta_full<float>();
    instantiate_furuta_full<ad::Dual>();
    instantiate_cart_double_pendulum<double>();
    instantiate_cart_double_pendulum<float>();
    instantiate_slider<double>();
    instantiate_slider<float>();
    instantiate_slider<ad::Dual>();
    instantiate_header_words<double>();
    instantiate_header_words<ad::Dual>();
}
