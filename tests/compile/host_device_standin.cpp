// Compiled (not run) by "generated headers compile with the CUDA qualifiers as attributes": with
// __CUDACC__ defined and __host__/__device__ standing for GCC attributes that change no code,
// every function of the headers still compiles and instantiates cleanly where nvcc puts them.
#include "chain_spatial_12.hpp"
#include "furuta_paper.hpp"
#include "instantiate_generated.hpp"
#include "rotary_double_pendulum.hpp"

DERIVE_INSTANTIATE(furuta_paper)
DERIVE_INSTANTIATE(rotary_double_pendulum)
DERIVE_INSTANTIATE(chain_spatial_12)

int main() {
    instantiate_furuta_paper<double>();
    instantiate_rotary_double_pendulum<float>();
    instantiate_chain_spatial_12<double>();
}
