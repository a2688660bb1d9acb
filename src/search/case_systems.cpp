#include "search/case_systems.hpp"

namespace thom {

CaseSystems::CaseSystems(const Parameters& params, int cover_depth)
    : map(params), cusp(map), ball(map), readings(map), pair(readings), cover(readings, cover_depth) {}

}  // namespace thom
