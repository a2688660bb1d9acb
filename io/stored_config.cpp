#include "io/stored_config.hpp"

#include "io/result_file.hpp"
#include "search/sweep.hpp"

namespace thom {
namespace {

bool same(const Interval& a, const Interval& b) { return lo(a) == lo(b) && hi(a) == hi(b); }
bool inside(const Interval& a, const Interval& b) { return lo(b) <= lo(a) && hi(a) <= hi(b); }

}  // namespace

JobConfig stored_config(const RunRecord& run, const std::string& file) {
  JobConfig c = parse_config(file + "[config]", run.config_text);
  c.path = run.config_path;
  auto refuse = [&](const std::string& why) {
    throw FileError(file + ": does not match its own config: " + why + " (edited?)");
  };
  if (run.is_sweep != c.sweep.active()) refuse(run.is_sweep ? "a sweep file without [sweep]" : "[sweep] in a single case");
  std::vector<bool> swept(7, false);
  if (run.sweep_parameters.size() != c.sweep.axes.size()) refuse("other swept parameters");
  for (std::size_t a = 0; a < c.sweep.axes.size(); ++a) {
    const int p = c.sweep.axes[a].parameter;
    if (run.sweep_parameters[a] != Parameters::kNames[p]) refuse("other swept parameters");
    swept[p] = true;
  }
  if (!c.sweep.active() && run.cells.empty()) refuse("no cell");
  for (std::size_t i = 0; i < run.cells.size(); ++i)
    for (int p = 0; p < kParamCount; ++p) {
      const Interval& x = run.cells[i].params[p];
      if (swept[p] ? !inside(x, c.manipulator[p]) : !same(x, c.manipulator[p]))
        refuse("cell " + std::to_string(i) + " has " + std::string(Parameters::kNames[p]) + " outside the config's");
    }
  if (run.grid_end > (c.sweep.active() ? sweep_cell_count(c.sweep) : 0)) refuse("grid cells beyond the sweep's grid");
  return c;
}

}  // namespace thom
