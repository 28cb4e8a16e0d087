// The generated models this example is built with.
#pragma once

#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "derive_runtime/model.hpp"

struct ModelEntry {
    std::string name;
    std::function<std::unique_ptr<derive_runtime::Model>()> make;
};

const std::vector<ModelEntry>& available_models();
