// The high-precision reference roots of the paper's cases (tests/data/
// paper_cases_reference.json), read with their decimals kept as text so that MPFR
// parses them exactly.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "design.hpp"
#include "newton.hpp"

namespace reference {

struct ReferencePair {
  JointPoint first, second;
};

struct PaperCase {
  std::string name;  // "a", "b", "d", "e", "f", "e_r3=0.5", "c_corner_0101", "c_centre"
  Design design;
  std::vector<JointPoint> cusps;
  std::vector<ReferencePair> nodes;
  std::vector<double> internal_motion_theta3;
  std::vector<std::string> cusp_text;  // the decimals as written, θ2 then θ3
};

std::vector<PaperCase> load_paper_cases(const std::string& json_path);
/// The case called `name`; throws when absent.
const PaperCase& find_case(const std::vector<PaperCase>& cases, const std::string& name);

}  // namespace reference
