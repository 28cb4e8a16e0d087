// One small emitter per language, each printing the same language-neutral ModelCode.
#pragma once

#include <string>

#include "codegen/function_code.hpp"

namespace derive {

/// The C++17 header: templated on the scalar type, inline, noexcept, in namespace code.name;
/// every function carries DERIVE_HOST_DEVICE (__host__ __device__ under nvcc, else nothing).
std::string emit_cpp(const ModelCode& code);

/// The C99 header and source: double only, every name prefixed with code.name.
struct CFiles {
    std::string header, source;
};
CFiles emit_c(const ModelCode& code);

}  // namespace derive
