// The collision analysis in the result file (io/FORMAT.md): /collision, /accessibility,
// /paths, /posture_change, and the raw paving of unfinished cells under
// /checkpoint/raw/collision. Every dataset exists in every file (0 rows without a
// collision analysis). result_writer / result_reader call these.
#pragma once

#include "io/h5_table.hpp"
#include "io/run_record.hpp"

namespace thom {

void write_collision(hid_t f, const RunRecord& run);
void write_collision_checkpoint(hid_t f, const RunRecord& run);
/// Reads back what write_collision and write_collision_checkpoint wrote (a file without
/// /collision, from before the collision analysis, reads as having none).
void read_collision(hid_t f, RunRecord& run);

inline constexpr const char* kPavingMeaning = "0 free, 1 colliding, 2 undecided";
inline constexpr const char* kAccessMeaning =
    "0 free (3-D: for every theta1), 1 colliding (3-D: for every theta1), 2 undecided, 3 free for the theta1 intervals listed";

}  // namespace thom
