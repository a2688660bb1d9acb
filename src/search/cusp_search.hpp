// Branch and bound for cusps on joint boxes: exclusion by σ and by the cusp system (each
// also by its mean-value form), interval Newton, and the checks of paper §4.2.1 on every root (σ may vanish, w ≠ 0,
// Df ≠ 0, and off the internal-motion lines: line_roots.hpp) before anything is called
// a cusp. src/DESIGN.md §Cusp system.
#pragma once

#include <vector>

#include "search/joint_domain.hpp"
#include "search/records.hpp"
#include "search/settings.hpp"
#include "search/stats.hpp"
#include "systems/cusp_system.hpp"

namespace thom {

class CuspProblem {
 public:
  using BoxType = Box<2>;

  CuspProblem(const CuspSystem& system, const JointDomain& domain, const SearchSettings& settings);

  void process(const Box<2>& x, std::vector<Box<2>>& children, SearchStats& stats) {
    step(x, children, stats, false);
  }
  /// One box; `deep`: below the precision, down to the floor (deep_attack.hpp).
  void step(const Box<2>& x, std::vector<Box<2>>& children, SearchStats& stats, bool deep);

  /// A box proved to hold a unique root of the system: a cusp (into `cusps`) when it
  /// passes the checks above, else nothing or an undecided box.
  void certify(const Box<2>& unique, SearchStats& stats);

  std::vector<CuspRecord> cusps;
  std::vector<UndecidedBox<2>> undecided;

 private:

  const CuspSystem& sys_;
  const JointDomain& domain_;
  const SearchSettings& settings_;
};


}  // namespace thom
