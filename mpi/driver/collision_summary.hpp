// The collision analysis in the printed summary: a tag on each cusp and node line
// (accessibility), the posture-change verdict beside the cusp count, and a section with
// the paving, the certificate and the paths.
#pragma once

#include <ostream>
#include <string>

#include "io/run_record.hpp"

namespace thom {

/// "" without a collision analysis.
std::string cusp_access_tag(const CellState& c, std::size_t cusp);
std::string node_access_tag(const CellState& c, std::size_t node);
std::string posture_tag(const CellState& c);
void print_collision(std::ostream& out, const CellState& c);

}  // namespace thom
