// Printing expressions in an order that does not depend on GiNaC's internal hashes.
#pragma once

#include <ginac/ginac.h>

#include <string>

namespace derive {

/// GiNaC orders terms by hash values that derive from the serial numbers of symbols, so its
/// own printing depends on how many symbols a process created before. This prints sums and
/// products with their operands sorted by their own printed text (numeric factors first),
/// in GiNaC's syntax: the same expression prints the same in every process and every model
/// object, and the text parses back to the same expression.
std::string stable_print(const GiNaC::ex& e);

}  // namespace derive
