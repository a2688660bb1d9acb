#include "search/case_systems.hpp"

namespace thom {

ParameterSystems::ParameterSystems(const Parameters& params) : map(params), ball(map), readings(map) {}

const CuspSystem& ParameterSystems::cusp() const {
  if (!cusp_) cusp_ = std::make_unique<CuspSystem>(map);
  return *cusp_;
}

CaseSystems::CaseSystems(const Parameters& params, int cover_depth)
    : ParameterSystems(params), pair(readings), cover(readings, cover_depth) {}

}  // namespace thom
