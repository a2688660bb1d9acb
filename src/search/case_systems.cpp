#include "search/case_systems.hpp"

namespace thom {

ParameterSystems::ParameterSystems(const Parameters& params) : map(params), cusp(map), ball(map), readings(map) {}

CaseSystems::CaseSystems(const Parameters& params, int cover_depth)
    : ParameterSystems(params), pair(readings), cover(readings, cover_depth) {}

}  // namespace thom
