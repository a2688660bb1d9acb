// thom_dh: what thom makes of a [dh] table (io/FORMAT.md), and a result in the table's
// own joint variables.
//
// usage: thom_dh CONFIG.cfg     the table, thom's parameters and the joint map
//        thom_dh RESULT.h5      the same for the config stored in a result file, then
//                               its cusps and nodes with q2, q3 (the table's joint
//                               variables, without their θ offsets) and (ρ², h)
// Exit status 2 for a bad config or file, or a config without [dh].
#include <cfenv>
#include <cstdio>
#include <iostream>
#include <string>

#include "arith/rounding.hpp"
#include "io/job_config.hpp"
#include "io/result_file.hpp"

namespace {

using thom::Interval;

std::string interval_text(const Interval& x) {
  char buf[96];
  if (thom::lo(x) == thom::hi(x)) std::snprintf(buf, sizeof buf, "%.17g", thom::lo(x) == 0.0 ? 0.0 : thom::lo(x));
  else std::snprintf(buf, sizeof buf, "[%.17g, %.17g]", thom::lo(x), thom::hi(x));
  return buf;
}

// The midpoint, printed rounding to nearest (glibc's printf follows the rounding mode).
std::string point_text(const Interval& x) {
  const double m = thom::mid(x);
  const int saved = std::fegetround();
  std::fesetround(FE_TONEAREST);
  char buf[48];
  std::snprintf(buf, sizeof buf, "%+.12f", m);
  std::fesetround(saved);
  return buf;
}

void print_conversion(const thom::JobConfig& c) {
  const thom::DhConfig& dh = *c.dh;
  std::cout << "[dh] of " << c.path << " (" << (dh.table.convention == thom::DhConvention::Classic ? "classic" : "modified")
            << " convention) as thom's parameters:\n[manipulator]\n";
  for (int i = 0; i < thom::kParamCount; ++i)
    std::cout << thom::Parameters::kNames[i] << " = " << interval_text(c.manipulator[i]) << "\n";
  std::cout << "\nthom's joint angles and workspace from the table's joint variables q and the tip's\n"
               "coordinate h along joint axis 1 (rho: distance from axis 1, the same in both):\n"
            << thom::describe(dh.conversion.map) << "\n";
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 2 || std::string(argv[1]) == "-h" || std::string(argv[1]) == "--help") {
    std::fprintf(stderr, "usage: thom_dh CONFIG.cfg | RESULT.h5\n");
    return 2;
  }
  const std::string path = argv[1];
  const bool result = path.size() > 3 && path.substr(path.size() - 3) == ".h5";
  try {
    thom::RunRecord run;
    thom::JobConfig c;
    if (result) {
      run = thom::read_run_file(path);
      c = thom::parse_config(run.config_path, run.config_text);
    } else {
      c = thom::load_config(path);
    }
    if (!c.dh) {
      std::fprintf(stderr, "thom_dh: %s has no [dh] section\n", c.path.c_str());
      return 2;
    }
    print_conversion(c);
    if (!result) return 0;
    if (run.cells.empty() || !run.cells[0].complete) {
      std::cout << "\n" << path << ": status " << run.status << ", no complete result to convert\n";
      return 0;
    }
    thom::UpwardRounding up;
    const thom::DhJointMap& m = c.dh->conversion.map;
    const thom::CaseReport& r = run.cells[0].report;
    std::cout << "\n" << path << " in the table's joint variables (midpoints of the certified boxes):\n"
              << "cusps: " << r.cusps.size() << (r.cusps_proved() ? " (proved)" : " (not proved: undecided boxes)") << "\n";
    int k = 0;
    for (const thom::CuspRecord& cusp : r.cusps)
      std::cout << "  c" << ++k << "  (q2, q3) = (" << point_text(m.q2_of(cusp.tight(0))) << ", "
                << point_text(m.q3_of(cusp.tight(1))) << ")   rho^2 = " << point_text(cusp.workspace(0))
                << ", h = " << point_text(m.h_of(cusp.workspace(1))) << "\n";
    std::cout << "nodes: " << r.nodes.size() << (r.nodes_proved() ? " (proved)" : " (not proved: undecided boxes)") << "\n";
    k = 0;
    for (const thom::NodeRecord& n : r.nodes)
      std::cout << "  n" << ++k << "  (" << point_text(m.q2_of(n.first(0))) << ", " << point_text(m.q3_of(n.first(1)))
                << ") & (" << point_text(m.q2_of(n.second(0))) << ", " << point_text(m.q3_of(n.second(1)))
                << ")   rho^2 = " << point_text(n.workspace(0)) << ", h = " << point_text(m.h_of(n.workspace(1))) << "\n";
    return 0;
  } catch (const thom::ConfigError& e) {
    std::fprintf(stderr, "thom_dh: %s\n", e.what());
  } catch (const thom::FileError& e) {
    std::fprintf(stderr, "thom_dh: %s\n", e.what());
  }
  return 2;
}
