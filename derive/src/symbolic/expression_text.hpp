// Expressions and matrices as one-line text (messages, diffs, canonical model text).
#pragma once

#include <ginac/ginac.h>

#include <string>

namespace derive {

/// An expression in the printer's stable term order (the same text on every run).
std::string format_expression(const GiNaC::ex& e);

/// Prints a matrix as [[a, b], [c, d]], a column as [a, b], a 1×1 as its entry.
std::string format_matrix(const GiNaC::matrix& m);

/// A number in a message: six significant digits ("%.6g"), e.g. 0.1, 1e+400 as inf.
std::string format_number(double v);

}  // namespace derive
