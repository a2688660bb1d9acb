// Run records with real solver content, for the result-file tests: the cusps, nodes,
// internal motion and undecided boxes come from running thom's searches, not from
// made-up numbers, so every column of the layout holds the kind of data it will hold.
#pragma once

#include "io/run_record.hpp"

namespace thom::samples {

/// Paper case e (4 cusps, 2 nodes), run to completion as a single case; nodes only
/// when asked (the cusp search alone takes milliseconds).
RunRecord case_e_record(bool search_nodes);

/// A four-cell record shaped like an interrupted sweep:
///  0: paper case f, every search done (internal motion, 2 nodes), singular-set boxes;
///  1: case e with coarse precisions, cusp items done and a few node items, the rest
///     outstanding (raw results in the checkpoint);
///  2: refined from cell 1 (depth 1), complete with boxes left undecided.
///  3: a verification design of cell 0 ([sweep] verify), cusp items done, node items
///     outstanding; two finished designs of cell 0 (agrees, inconclusive) in `verified`.
/// The cells are point manipulators, not the grid its [sweep] line would make: only
/// the content matters here.
RunRecord interrupted_sweep_record();

}  // namespace thom::samples
