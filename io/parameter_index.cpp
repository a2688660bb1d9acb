#include "io/parameter_index.hpp"

#include "model/parameters.hpp"

namespace thom {

int parameter_index(const std::string& name) {
  for (int i = 0; i < kParamCount; ++i)
    if (Parameters::kNames[i] == name) return i;
  return -1;
}

}  // namespace thom
