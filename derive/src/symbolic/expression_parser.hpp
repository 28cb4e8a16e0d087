// A strict parser for expressions in GiNaC's syntax, with exact error positions.
#pragma once

#include <ginac/ginac.h>

#include <cstddef>
#include <functional>
#include <map>
#include <string>

#include "base/diagnostics.hpp"

namespace derive {

/// Names an expression may use, each bound to a GiNaC expression (usually a symbol).
using SymbolTable = std::map<std::string, GiNaC::ex>;

/// Names of the table that an expression may not use where it stands (a velocity in a
/// potential), each with the reason reported at the name's own line and column.
using RefusedNames = std::map<std::string, std::string>;

/// Deepest nesting of parentheses and operators accepted; far below the depth at which
/// recursion would exhaust the stack (GiNaC's own parser crashes near 10 000 levels).
inline constexpr int max_expression_depth = 256;

/// Largest number of terms an expression may have once expanded (bounded from above without
/// expanding it): the derivation expands every expression, and GiNaC cannot be interrupted.
/// A rigid-body model's energies have tens to hundreds of terms.
inline constexpr double max_expanded_terms = 20000;

/// Largest integer exponent accepted; a mechanical model needs small powers.
inline constexpr long max_integer_exponent = 64;

/// Largest exact number (numerator or denominator, in bits) an expression may build: 2^4096 is
/// far beyond a double (2^1024), so no model needs more.
inline constexpr long max_number_bits = 4096;

/// Parses `text` (GiNaC syntax: + - * / ^, parentheses, sin cos tan sqrt exp log abs, Pi)
/// against `symbols` only: an unknown name is an error, never a new symbol. Decimal
/// literals become exact rationals (0.25 is 1/4) so that symbolic comparisons are exact.
/// Errors are reported at `start` shifted by the column of the offending token: a name in
/// `refused`, and a constant that is not real or beyond the range of a double (sqrt(-1),
/// 1e400: see real_constants.hpp), at the operator, function or number that makes it.
GiNaC::ex parse_expression(const std::string& text, const SymbolTable& symbols,
                           const SourcePos& start, const RefusedNames& refused = {});

/// Same, errors reported where `where` places byte `offset` of `text` (for text decoded from a
/// TOML string: escapes and line breaks in the file, see toml_access::string_positions).
GiNaC::ex parse_expression(const std::string& text, const SymbolTable& symbols,
                           const std::function<SourcePos(std::size_t offset)>& where, const RefusedNames& refused = {});

}  // namespace derive
