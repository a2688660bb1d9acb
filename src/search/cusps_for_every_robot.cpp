#include "search/cusps_for_every_robot.hpp"

#include "newton/interval_newton.hpp"
#include "search/cusp_search.hpp"

namespace thom {

std::optional<std::vector<CuspRecord>> cusps_for_every_robot(const CuspSystem& box_system, const JointDomain& domain,
                                                             const SearchSettings& settings,
                                                             const std::vector<CuspRecord>& centre) {
  CuspProblem checks(box_system, domain, settings);
  SearchStats stats;
  for (const CuspRecord& c : centre) {
    Box<2> unique;
    if (!prove_by_inflation<2>(box_system, c.tight, domain.box(), settings.newton, unique)) return std::nullopt;
    if (domain.locate(unique) != Where::Inside) return std::nullopt;
    const std::size_t before = checks.cusps.size();
    checks.certify(unique, stats);
    if (checks.cusps.size() != before + 1 || !checks.undecided.empty()) return std::nullopt;
  }
  // Disjoint (in every lift): distinct roots for every robot.
  const std::vector<CuspRecord>& out = checks.cusps;
  for (std::size_t i = 0; i < out.size(); ++i)
    for (std::size_t k = i + 1; k < out.size(); ++k)
      if (locate_mod_2pi(out[i].unique(0), out[k].unique(0)) != Where::Outside &&
          locate_mod_2pi(out[i].unique(1), out[k].unique(1)) != Where::Outside)
        return std::nullopt;
  return out;
}

}  // namespace thom
