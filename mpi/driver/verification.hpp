// Verification of proved sweep cells ([sweep] verify = N): the N point designs drawn in
// a proved cell, the search settings they are solved with, and the verdict of comparing
// a design's counts with its cell's. Free of MPI and HDF5; JobState uses it.
#pragma once

#include <cstdint>
#include <vector>

#include "io/job_config.hpp"
#include "io/run_record.hpp"
#include "search/resolve.hpp"

namespace thom {

/// The `n` designs that check `cell`: each swept parameter a double drawn uniformly in the
/// cell's range, the other parameters as in the cell. Deterministic: the generator is
/// seeded with the bits of the cell's bounds, so the designs depend on the cell alone
/// (not on the rank count, the order cells finish in, or a resume).
std::vector<Parameters> verification_designs(const Parameters& cell, const SweepSpec& spec, int n);
/// The `n` witnesses of a boundary leaf ([sweep] witnesses), kept away from the leaf's
/// faces by kWitnessMargin of each swept range (there a neighbouring leaf's class may
/// hold): first one near each of its corners (each coordinate drawn between 1 and 2
/// margins from its face), in pairs of opposite corners (2 of them for n = 2, all four
/// of a 2-D leaf for n = 4), then designs drawn as verification_designs, from the same
/// stream. A class change along a curve that crosses the leaf from face to face leaves
/// corners on both of its sides (unless it cuts one off within 2 margins), so with
/// n ≥ 2^(swept axes) witnesses on both sides are drawn whatever its direction; random
/// designs may all fall on one side (the onset d4 = d3 crosses the leaves of a symmetric
/// grid through two corners: only the other two are on its two sides). The draws keep
/// witnesses off the special designs of a grid (exact corners, d4 = d3).
std::vector<Parameters> witness_designs(const Parameters& cell, const SweepSpec& spec, int n);
inline constexpr double kWitnessMargin = 0.05;

/// The settings a cell of `role` at refinement `depth` is searched with: the job's; for a
/// verification design or a witness the same with cusp_precision at most
/// kVerifyCuspPrecision (a coarse cell precision is for the parameter proofs; a point
/// search that coarse may leave boxes undecided); for a sweep cell at refine_depth the
/// cusp precision is [sweep] leaf_precision, if set (such a cell is never refined: its
/// continuation may cut finer instead). A leaf searched a second time (`retried`: its
/// witnesses left it unexplained) has [sweep] retry_precision and retry_budget. The job's
/// band width is kept.
SearchSettings cell_settings(const JobConfig& config, CellRole role, int depth, bool retried = false);
inline constexpr double kVerifyCuspPrecision = 1e-4;
/// The precision of the singular-set covering written for a cell of `role` (0: none;
/// verification designs have none).
inline double singular_set_precision(const JobConfig& config, CellRole role) {
  return role == CellRole::Sweep ? config.singular_set_precision : 0.0;
}

/// Counts of a resolved report; -1 for a search that did not run.
struct SearchCounts {
  std::int32_t cusps = -1, nodes = -1;
};
SearchCounts counts_of(const CaseReport& report);
/// Nothing undecided in any search that ran.
bool fully_proved(const CaseReport& report);

/// A design against its cell: inconclusive unless the design is fully proved; then
/// agrees when every count both searched is equal, else disagrees.
Verdict verification_verdict(const SearchCounts& cell, const SearchCounts& design, bool design_proved);

}  // namespace thom
