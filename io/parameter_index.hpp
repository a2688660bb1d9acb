// Parameters by name, as written in configs and result files.
#pragma once

#include <string>

namespace thom {

/// Index of `name` in Parameters::kNames, -1 if it names no parameter.
int parameter_index(const std::string& name);

}  // namespace thom
