// thom_oracle_counts: the independent oracle's counts (census.hpp: MPFR, no code shared
// with thom) of point designs read from stdin, for audits of result files
// (tests/bench/audit_chart).
//
// usage: thom_oracle_counts [--grid N] [--joints LO2 HI2 LO3 HI3]
// J is the box of the --joints decimals (θ2 then θ3), the whole torus without it; a node
// counts when both its points lie in J, as in thom.
// Each input line: TAG d2 d3 d4 r2 r3 beta2 beta3 (decimals, parsed exactly by MPFR).
// Each output line: TAG CUSPS NODES LINES UNRESOLVED, LINES the number of internal-motion
// lines, UNRESOLVED the candidates Newton did not settle (the counts are then not the
// oracle's word). A malformed line: one message naming it, exit status 2.
#include <cstdlib>
#include <iostream>
#include <sstream>
#include <string>

#include "census.hpp"

namespace {

const char* const kPi = "3.14159265358979323846264338327950288";

[[noreturn]] void fail(const std::string& why) {
  std::cerr << "thom_oracle_counts: " << why << "\n";
  std::exit(2);
}

}  // namespace

int main(int argc, char** argv) {
  reference::CensusOptions options;
  options.joints.lo2 = options.joints.lo3 = std::string("-") + kPi;
  options.joints.hi2 = options.joints.hi3 = kPi;
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--grid" && i + 1 < argc) {
      options.grid = std::atoi(argv[++i]);
      if (options.grid < 16) fail("--grid: expected a whole number >= 16, got '" + std::string(argv[i]) + "'");
    } else if (a == "--joints" && i + 4 < argc) {
      options.joints.lo2 = argv[++i], options.joints.hi2 = argv[++i];
      options.joints.lo3 = argv[++i], options.joints.hi3 = argv[++i];
    } else {
      fail("unknown argument '" + a + "' (usage: thom_oracle_counts [--grid N] [--joints LO2 HI2 LO3 HI3] < designs)");
    }
  }
  std::string line;
  for (int n = 1; std::getline(std::cin, line); ++n) {
    if (line.empty()) continue;
    std::istringstream in(line);
    std::string tag, extra;
    reference::Design d;
    if (!(in >> tag >> d.d2 >> d.d3 >> d.d4 >> d.r2 >> d.r3 >> d.beta2 >> d.beta3) || (in >> extra))
      fail("stdin line " + std::to_string(n) + ": expected TAG d2 d3 d4 r2 r3 beta2 beta3, got '" + line + "'");
    try {
      const reference::Census c = reference::take_census(d, options);
      std::cout << tag << ' ' << c.cusps.size() << ' ' << c.nodes.size() << ' ' << c.internal_motion.size() << ' '
                << c.unresolved_cusp_candidates + c.unresolved_node_candidates << std::endl;
    } catch (const std::exception& e) {
      fail("stdin line " + std::to_string(n) + " (" + d.describe() + "): " + e.what());
    }
  }
  return 0;
}
