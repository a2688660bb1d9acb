// Certified boundaries ([sweep] witnesses = N; io/FORMAT.md, "Boundary leaves"). A sweep
// leaf left unproved at the final depth is shown to be a true boundary between classes
// when two of the point designs drawn inside it are proved (each a single robot, fully
// proved) with different classes: a different cusp count, node count, or one with
// internal motion and one without. Then no single class holds for the whole leaf, and a
// count-changing design lies inside it. A leaf that holds a robot at the onset of
// internal motion (one double line, where its neighbours have none or two) is a boundary
// by that alone (src/search/internal_motion.hpp). Pure bookkeeping over a run's records.
#pragma once

#include <cstdint>
#include <vector>

#include "io/run_record.hpp"

namespace thom {

enum class BoundaryVerdict : std::int8_t {
  Certified = 0,    // two proved witnesses of different classes
  SameClass = 1,    // every proved witness has the same class: unexplained
  TooFewProved = 2, // fewer than two witnesses proved: unexplained
  Pending = 3,      // witnesses still running (interrupted run)
  Onset = 4,        // certified without witnesses: the leaf holds a robot at the onset of
                    // internal motion (reaches_the_onset: d3 = d4 at r3 = β3 = 0)
};
inline constexpr const char* kBoundaryVerdictMeaning =
    "0 certified (two proved designs of different classes), 1 unexplained: the proved designs agree, "
    "2 unexplained: fewer than two designs proved, 3 witnesses not finished, "
    "4 certified: the leaf holds a robot at the onset of internal motion (d3 = d4, r3 = beta3 = 0: one double line)";

struct BoundaryRecord {
  std::int32_t cell = -1;  // the boundary leaf (a sweep cell, status Boundary)
  BoundaryVerdict verdict = BoundaryVerdict::Pending;
  std::int32_t first = -1, second = -1;  // Certified: the samples of the two designs
  std::int32_t proved = 0, drawn = 0;    // witnesses fully proved, witnesses finished
};

/// The record of one boundary leaf `cell` (index in the run) from its finished witnesses;
/// `open`: some of its witnesses are still running.
BoundaryRecord judge_boundary(const CellState& leaf, std::int32_t cell, const std::vector<const VerifyRecord*>& witnesses,
                              bool open);

/// The leaf's witnesses left it unexplained: none certifies it, and it does not reach the
/// onset (SameClass or TooFewProved).
inline bool unexplained(const BoundaryRecord& b) {
  return b.verdict == BoundaryVerdict::SameClass || b.verdict == BoundaryVerdict::TooFewProved;
}

/// One record per complete boundary leaf of a sweep with witnesses (in cell order); the
/// first two samples of different classes, in sample order; without them, Onset when
/// the leaf reaches the onset of internal motion.
std::vector<BoundaryRecord> certify_boundaries(const RunRecord& run);

struct BoundaryTally {
  std::size_t leaves = 0, certified = 0, unexplained = 0, pending = 0;
  std::size_t onset = 0;  // of the certified, those by the onset (BoundaryVerdict::Onset)
};
BoundaryTally tally_boundaries(const std::vector<BoundaryRecord>& records);

}  // namespace thom
