// Field-by-field comparison of run records, down to the bits of every bound: a file
// must give back exactly what was written.
#pragma once

#include "io/run_record.hpp"

namespace thom::samples {

/// Adds a GoogleTest failure naming the field for every difference.
void expect_same_record(const RunRecord& expected, const RunRecord& actual);

}  // namespace thom::samples
