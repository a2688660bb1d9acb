// write_run_file: the RunRecord in the layout of io/FORMAT.md, into a temporary file
// beside the target that is renamed over it once complete.
#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>

#include "arith/constants.hpp"
#include "io/h5_digest.hpp"
#include "io/collision_layout.hpp"
#include "io/job_config.hpp"
#include "io/result_file.hpp"
#include "io/result_layout.hpp"
#include "systems/map_readings.hpp"

namespace thom {
namespace {

// What the record does not hold itself comes from its config: J and the precisions.
// A record whose config text does not parse (it always does when thom wrote it) still
// gets a file, with NaN precisions and bands spanning [-π, π].
struct ConfigFacts {
  Interval theta2 = Interval(-hi(pi_interval()), hi(pi_interval()), true);
  double cusp_precision = std::numeric_limits<double>::quiet_NaN();
  double node_precision = std::numeric_limits<double>::quiet_NaN();
  std::optional<Parameters> box;  // the job's parameter box (a sweep: its ranges)
};

ConfigFacts facts_of(const RunRecord& run) {
  ConfigFacts f;
  try {
    const JobConfig c = parse_config(run.config_path, run.config_text);
    f.theta2 = c.search.theta2;
    f.cusp_precision = c.search.cusp_precision;
    f.node_precision = c.search.node_precision;
    f.box = c.manipulator;
  } catch (const ConfigError&) {
  }
  return f;
}

// Sweep cells come first; verification cells not yet finished follow them.
std::int64_t sweep_cell_count(const RunRecord& run) {
  std::int64_t n = 0;
  for (const CellState& c : run.cells) n += c.role == CellRole::Sweep ? 1 : 0;
  return n;
}

void check_cells(const RunRecord& run) {
  const auto n = static_cast<std::int64_t>(run.cells.size());
  for (const WorkItem& w : run.outstanding)
    if (w.cell < 0 || w.cell >= n)
      throw h5::WriteError("work item " + std::to_string(w.id) + " belongs to no cell");
  const std::int64_t sweep_cells = sweep_cell_count(run);
  for (std::size_t i = 0; i < run.cells.size(); ++i) {
    const CellState& c = run.cells[i];
    if (c.parent < -1 || c.parent >= n) throw h5::WriteError("the parent of cell " + std::to_string(i) + " is not a cell");
    if (c.internal_motion.lines.size() != c.internal_motion.bands.size())
      throw h5::WriteError("cell " + std::to_string(i) + " has internal-motion lines without bands");
    const bool verification = c.role != CellRole::Sweep;  // a verification design or a witness
    if (verification != (static_cast<std::int64_t>(i) >= sweep_cells))
      throw h5::WriteError("verification cell " + std::to_string(i) + " does not come after every sweep cell");
    if (verification && (c.verifies < 0 || c.verifies >= sweep_cells))
      throw h5::WriteError("verification cell " + std::to_string(i) + " verifies no sweep cell");
  }
  for (const VerifyRecord& v : run.verified)
    if (v.cell < 0 || v.cell >= sweep_cells)
      throw h5::WriteError("a verification design refers to no sweep cell");
}

std::vector<int> swept_parameters(const RunRecord& run) {
  std::vector<int> swept;
  for (const std::string& name : run.sweep_parameters) {
    const int p = parameter_index(name);
    if (p < 0) throw h5::WriteError("unknown swept parameter '" + name + "'");
    swept.push_back(p);
  }
  return swept;
}

void write_root_attributes(hid_t f, const RunRecord& run, const ConfigFacts& facts) {
  SearchStats cusp, node;
  double cusp_seconds = 0.0, node_seconds = 0.0;
  bool any = false, cusps_proved = true, nodes_proved = true;
  for (const CellState& c : run.cells) {
    if (c.role != CellRole::Sweep) continue;  // verification work is no result of the job
    // A complete cell's report supersedes its raw results (which may be dropped).
    cusp += c.complete ? c.report.cusp_stats : c.collected.cusp_stats;
    node += c.complete ? c.report.node_stats : c.collected.node_stats;
    cusp_seconds += c.complete ? c.report.cusp_seconds : c.collected.cusp_seconds;
    node_seconds += c.complete ? c.report.node_seconds : c.collected.node_seconds;
    if (c.status == CellStatus::Refined) continue;  // its finer cells carry the answer
    any = true;
    cusps_proved = cusps_proved && c.complete && c.report.cusps_proved();
    nodes_proved = nodes_proved && c.complete && c.report.nodes_proved();
  }
  h5::write_attribute(f, "/", "format", kFormatName);
  h5::write_attribute(f, "/", "version", run.version);
  h5::write_attribute(f, "/", "config", run.config_text);
  h5::write_attribute(f, "/", "config_path", run.config_path);
  h5::write_attribute(f, "/", "ranks", run.ranks);
  h5::write_attribute(f, "/", "status", run.status);
  h5::write_attribute(f, "/", "wall_seconds", run.wall_seconds);
  h5::write_attribute(f, "/", "cusp_boxes", cusp.boxes);
  h5::write_attribute(f, "/", "node_boxes", node.boxes);
  h5::write_attribute(f, "/", "cusp_newton_calls", cusp.newton_calls);
  h5::write_attribute(f, "/", "node_newton_calls", node.newton_calls);
  h5::write_attribute(f, "/", "cusp_bisections", cusp.bisections);
  h5::write_attribute(f, "/", "node_bisections", node.bisections);
  h5::write_attribute(f, "/", "cusp_seconds", cusp_seconds);
  h5::write_attribute(f, "/", "node_seconds", node_seconds);
  h5::write_attribute(f, "/", "cusps_proved", static_cast<std::int8_t>(any && cusps_proved));
  h5::write_attribute(f, "/", "nodes_proved", static_cast<std::int8_t>(any && nodes_proved));
  h5::write_attribute(f, "/", "cusp_precision", facts.cusp_precision);
  h5::write_attribute(f, "/", "node_precision", facts.node_precision);
  h5::write_attribute(f, "/", "sweep", static_cast<std::int8_t>(run.is_sweep));
  const VerifyTally t = tally_verification(run);
  h5::write_attribute(f, "/", "verify_checked", static_cast<std::uint64_t>(t.checked));
  h5::write_attribute(f, "/", "verify_disagreements", static_cast<std::uint64_t>(t.disagreements));
  h5::write_attribute(f, "/", "verify_inconclusive", static_cast<std::uint64_t>(t.inconclusive));
}

// /parameters: the box of the whole job, the hull of its cells; while grid cells are
// still to be made (they are made as the run needs them), the config's box.
void write_parameters(hid_t f, const RunRecord& run, const ConfigFacts& facts) {
  Table<double> t({2});
  const bool from_config = (run.grid_next < run.grid_end || run.cells.empty()) && facts.box;
  for (int p = 0; p < kParamCount && from_config; ++p) {
    t.values.push_back(lo((*facts.box)[p]));
    t.values.push_back(hi((*facts.box)[p]));
  }
  for (int p = 0; p < kParamCount && !from_config; ++p) {
    double l = std::numeric_limits<double>::quiet_NaN(), h = l;
    for (std::size_t i = 0; i < run.cells.size(); ++i) {
      const Interval& x = run.cells[i].params[p];  // verification designs lie inside cells
      l = i == 0 ? lo(x) : std::min(l, lo(x));
      h = i == 0 ? hi(x) : std::max(h, hi(x));
    }
    t.values.push_back(l);
    t.values.push_back(h);
  }
  h5::write_table(f, "/parameters", t);
  h5::write_attribute(f, "/parameters", "names", kParameterNames);
}

// The images (ρ², z) of the singular-set boxes of one cell.
std::vector<Box<2>> images(const CellState& c) {
  std::vector<Box<2>> out;
  if (c.singular_set.empty()) return out;
  UpwardRounding up;
  const KinematicMap map(c.params);
  const MapReadings readings(map);
  for (const Box<2>& b : c.singular_set) {
    Interval sigma;
    IVector<2> f;
    readings.sigma_and_image(b, sigma, f);
    out.push_back(f);
  }
  return out;
}

void write_results(hid_t f, const RunRecord& run, const ConfigFacts& facts) {
  CellColumns cells;
  CuspColumns cusps;
  NodeColumns nodes;
  UndecidedColumns undecided;
  InternalMotionColumns motion;
  SingularSetColumns singular;
  for (std::size_t i = 0; i < run.cells.size(); ++i) {
    const CellState& c = run.cells[i];
    const auto cell = static_cast<std::int32_t>(i);
    cells.add(c);
    if (c.role != CellRole::Sweep) continue;  // only /cells and the checkpoint hold it
    const InternalMotion& im = c.internal_motion;
    for (std::size_t k = 0; k < im.bands.size(); ++k)
      motion.add(facts.theta2, im.bands[k], im.lines[k], im.set_aside, k < im.proved.size() && im.proved[k], cell);
    const std::vector<Box<2>> image = images(c);
    for (std::size_t k = 0; k < c.singular_set.size(); ++k) singular.add(c.singular_set[k], image[k], cell);
    if (!c.complete) continue;  // only resolved answers are results
    for (const CuspRecord& r : c.report.cusps) cusps.add(r, cell);
    for (const NodeRecord& r : c.report.nodes) nodes.add(r, cell);
    undecided.add_all(c.report, cell);
  }
  cells.write(f, "/cells");
  cusps.write(f, "/cusps");
  nodes.write(f, "/nodes");
  undecided.write(f, "/indeterminate");
  motion.write(f, "/internal_motion");
  singular.write(f, "/singular_set");
  if (run.is_sweep) {
    SweepColumns sweep(swept_parameters(run));
    for (const CellState& c : run.cells)
      if (c.role == CellRole::Sweep) sweep.add(c);
    sweep.write(f, "/sweep");
  }
  VerifyColumns verify, witness;
  for (const VerifyRecord& v : run.verified) (v.role == CellRole::Witness ? witness : verify).add(v);
  verify.write(f, "/verify");
  witness.write(f, "/witness");
  BoundaryColumns boundary;
  for (const BoundaryRecord& b : certify_boundaries(run)) boundary.add(b);
  boundary.write(f, "/boundary");
}

void write_checkpoint(hid_t f, const RunRecord& run) {
  h5::create_group(f, "/checkpoint");
  h5::write_attribute(f, "/checkpoint", "next_item_id", run.next_item_id);
  h5::write_attribute(f, "/checkpoint", "grid_next", run.grid_next);
  h5::write_attribute(f, "/checkpoint", "grid_end", run.grid_end);
  ItemColumns items;
  for (const WorkItem& w : run.outstanding) items.add(w);
  items.write(f, "/checkpoint");

  CollectorColumns raw;
  CuspColumns cusps;
  BallRootColumns roots, pair_roots;
  UndecidedColumns undecided;
  for (std::size_t i = 0; i < run.cells.size(); ++i) {
    const CellState& c = run.cells[i];
    if (c.complete) continue;
    const auto cell = static_cast<std::int32_t>(i);
    const CaseCollector& k = c.collected;
    raw.add(k, cell);
    for (const CuspRecord& r : k.cusps) cusps.add(r, cell);
    for (const BallRoot& r : k.ball_roots) roots.add(r, cell);
    for (const BallRoot& r : k.pair_roots) pair_roots.add(r, cell);
    undecided.add_all(k, cell);
  }
  raw.write(f, "/checkpoint/raw");
  cusps.write(f, "/checkpoint/raw/cusps");
  roots.write(f, "/checkpoint/raw/ball_roots");
  pair_roots.write(f, "/checkpoint/raw/pair_roots");
  undecided.write(f, "/checkpoint/raw/indeterminate");
  write_collision_checkpoint(f, run);
}

void write_record(hid_t f, const RunRecord& run) {
  check_cells(run);
  const ConfigFacts facts = facts_of(run);
  write_root_attributes(f, run, facts);
  write_parameters(f, run, facts);
  write_results(f, run, facts);
  write_collision(f, run);
  h5::create_group(f, "/balance");
  write_balance(f, "/balance", run.balance);
  write_checkpoint(f, run);
}

std::string directory_of(const std::string& path) {
  const std::size_t slash = path.rfind('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

// Data on disk before the rename makes it visible, so a crash never leaves a target
// that names a half-written file.
void sync_path(const std::string& path, int flags) {
  const int fd = ::open(path.c_str(), flags);
  if (fd < 0) return;
  ::fsync(fd);
  ::close(fd);
}

}  // namespace

void write_run_file(const std::string& path, const RunRecord& run) {
  h5::silence_errors();
  const std::string tmp = temporary_path(path);
  try {
    h5::Handle file = h5::create_file(tmp);
    write_record(file.get(), run);
    // Last: the digest of everything written (read back from the file itself).
    h5::write_attribute(file.get(), "/", h5::kDigestAttribute, h5::content_digest(file.get()));
    if (H5Fclose(file.release()) < 0) throw h5::WriteError("cannot close " + tmp + " (" + h5::last_error() + ")");
    sync_path(tmp, O_RDONLY);
    if (std::rename(tmp.c_str(), path.c_str()) != 0)
      throw h5::WriteError("cannot rename " + tmp + ": " + std::strerror(errno));
    sync_path(directory_of(path), O_RDONLY | O_DIRECTORY);
  } catch (const std::exception& e) {
    std::remove(tmp.c_str());
    throw FileError(path + ": cannot write the result file: " + e.what());
  }
}

}  // namespace thom
