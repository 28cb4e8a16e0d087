// Compiled (not run) by the warning tests: the recursive headers (unrolled and loop forms),
// every function, for T = double, float and a dual number, under -Wall -Wextra -Wshadow
// -Wconversion -Wsign-conversion -Werror.
#include "dual.hpp"
#include "cart_double_pendulum_tree.hpp"
#include "chain_planar_6.hpp"
#include "chain_spatial_12.hpp"
#include "instantiate_generated.hpp"

DERIVE_INSTANTIATE(chain_planar_6)
DERIVE_INSTANTIATE(chain_spatial_12)
DERIVE_INSTANTIATE(cart_double_pendulum_tree)

int main() {
    instantiate_chain_planar_6<double>();
    instantiate_chain_planar_6<float>();
    instantiate_chain_planar_6<ad::Dual>();
    instantiate_chain_spatial_12<double>();
    instantiate_chain_spatial_12<float>();
    instantiate_chain_spatial_12<ad::Dual>();
    instantiate_cart_double_pendulum_tree<double>();
    instantiate_cart_double_pendulum_tree<float>();
    instantiate_cart_double_pendulum_tree<ad::Dual>();
}
