// The constants generated code can hold: real numbers within the range of a double.
#pragma once

#include <ginac/ginac.h>

#include <optional>
#include <string>

namespace derive {

/// Why `e` holds a constant that no real double represents — not real (sqrt(-1) is I,
/// log(-2) is complex) or beyond ±1.8e308 (1e400) — or nothing when every constant is fine.
/// Looks at each number and each symbol-free subexpression (evaluated numerically).
std::optional<std::string> unrepresentable_constant(const GiNaC::ex& e);

}  // namespace derive
