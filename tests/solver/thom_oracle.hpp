// Bridges between thom and the oracle (tests/reference): thom's parameters and joint box
// from the oracle's decimal strings, containment of MPFR points in thom's boxes, and
// the serial run of one case.
#pragma once

#include <string>

#include "arith/box.hpp"
#include "census.hpp"
#include "design.hpp"
#include "newton.hpp"
#include "search/resolve.hpp"

namespace thom_test {

/// The tightest interval of a decimal (thom::parse_decimal); throws on a bad literal.
thom::Interval decimal(const std::string& text);
/// The hull of two decimals.
thom::Interval decimal_hull(const std::string& lo, const std::string& hi);

/// Point parameters as thom reads them: each decimal its tightest interval.
thom::Parameters parameters_of(const reference::Design& d);

/// The paper's settings: J = hull of [−3.1415, 3.1415]², node precision 2.5e-10.
thom::SearchSettings paper_settings(double cusp_precision = 1e-4, bool nodes = true);
/// The same with J the whole torus (θ2, θ3 ∈ the tightest enclosure of [−π, π]):
/// continuation needs a J without border.
thom::SearchSettings torus_settings(double cusp_precision, bool nodes);
/// The oracle's census over that torus.
reference::CensusOptions torus_census();

/// v ∈ x, decided exactly (an MPFR number against two doubles).
bool contains(const thom::Interval& x, const reference::Real& v);
/// The angle point t lies in b in some lift (t + 2πk, k ∈ {−1, 0, 1}, per coordinate).
bool contains_angles(const thom::Box<2>& b, const reference::JointPoint& t);
/// The midpoint of a box as an MPFR start point.
reference::JointPoint midpoint_of(const thom::Box<2>& b);

/// The serial use of thom's API; wall-clock seconds in `seconds`.
thom::CaseReport run_case(const thom::Parameters& p, const thom::SearchSettings& s,
                          double* seconds = nullptr);

std::string describe(const thom::Box<2>& b);

/// Every digit of a double, as a decimal (the oracle parses it exactly).
std::string exact(double v);

/// Tolerance boxes: d2, d3, d4, r2 (i = 0..3) of a design, and v ± 0.005 as a decimal (so
/// the corners are exactly the decimals thom encloses).
std::string* tolerance_field(reference::Design& d, int i);
std::string shifted(const std::string& v, int sign);
/// The design with d2, d3, d4 and r2 each ± 0.005.
thom::Parameters tolerance_box(const reference::Design& nominal);

}  // namespace thom_test
