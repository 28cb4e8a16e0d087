// Names a model may give: identifiers that cannot break the generated C++ or C.
#pragma once

#include <string>

namespace derive {

/// Why `name` cannot name anything in a model (a coordinate, parameter, input, body, the
/// model or its namespace), or "" when it can. Refused: C and C++ keywords, macros of the
/// standard headers the generated code includes or a user's file commonly does (<cmath>,
/// <math.h>, <cerrno>, <cassert>, <cstdio>, <cstdlib>, <cstddef>) and the compilers'
/// predefined ones (`linux`, `unix`), names with "__" (reserved to the implementation), the
/// functions and constants of the expression syntax, and the generated code's own `T`,
/// `Params`, `std` and `pow`.
std::string reserved_because(const std::string& name);

/// A letter, then letters, digits or _, at most 64 characters.
bool is_identifier(const std::string& name);

/// True for a name usable as a C++ identifier and model name (an identifier, not reserved).
bool is_cpp_identifier(const std::string& name);

}  // namespace derive
