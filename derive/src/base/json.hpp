// JSON text: string literals and lists of them, for the machine-readable reports.
#pragma once

#include <string>
#include <vector>

namespace derive {

/// JSON string literal with escapes.
std::string json_string(const std::string& s);

/// JSON array of string literals.
std::string json_list(const std::vector<std::string>& items);

}  // namespace derive
