// read_run_file: a RunRecord back from a file written by write_run_file, with every
// check needed to tell a thom file from a foreign, truncated or damaged one.
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <set>

#include "io/h5_digest.hpp"
#include "io/message_text.hpp"
#include "io/collision_layout.hpp"
#include "io/result_file.hpp"
#include "io/result_layout.hpp"

namespace thom {
namespace {

// A value from the file, fit for a one-line message.
std::string printable(const std::string& s) { return excerpt(s, 40); }

std::vector<std::string> split_names(const std::string& s) {
  std::vector<std::string> names;
  std::size_t start = 0;
  while (!s.empty()) {
    const std::size_t comma = s.find(',', start);
    names.push_back(s.substr(start, comma - start));
    if (comma == std::string::npos) break;
    start = comma + 1;
  }
  return names;
}

class Reader {
 public:
  explicit Reader(hid_t f) : f_(f) {}

  RunRecord read() {
    read_root();
    read_cells();
    read_results();
    read_verify();
    if (run_.is_sweep) read_sweep();
    run_.balance = read_balance(f_, "/balance");
    read_checkpoint();
    read_collision(f_, run_);
    return std::move(run_);
  }

 private:
  hid_t f_;
  RunRecord run_;

  std::size_t sweep_cells_ = 0;  // rows of /cells before the verification cells

  const CellState& sweep_cell(std::int32_t index, const std::string& table) {
    if (index < 0 || static_cast<std::size_t>(index) >= sweep_cells_)
      throw h5::LayoutError("'" + table + "' refers to sweep cell " + std::to_string(index) + ", which does not exist");
    return run_.cells[index];
  }

  CellState& cell(std::int32_t index, const std::string& table) {
    if (index < 0 || static_cast<std::size_t>(index) >= run_.cells.size())
      throw h5::LayoutError("'" + table + "' refers to cell " + std::to_string(index) + ", which does not exist");
    return run_.cells[index];
  }

  void read_root() {
    run_.version = h5::read_string_attribute(f_, "/", "version");
    run_.config_text = h5::read_string_attribute(f_, "/", "config");
    run_.config_path = h5::read_string_attribute(f_, "/", "config_path");
    run_.ranks = h5::read_attribute<std::int32_t>(f_, "/", "ranks");
    run_.status = h5::read_string_attribute(f_, "/", "status");
    run_.wall_seconds = h5::read_attribute<double>(f_, "/", "wall_seconds");
    run_.is_sweep = h5::read_attribute<std::int8_t>(f_, "/", "sweep") != 0;
    if (h5::read_table<double>(f_, "/parameters", {2}).rows() != 7)
      throw h5::LayoutError("dataset '/parameters' does not have 7 rows");
  }

  void read_cells() {
    CellColumns cells;
    cells.read(f_, "/cells");
    for (std::size_t i = 0; i < cells.size(); ++i) run_.cells.push_back(cells.at(i));
    for (const CellState& c : run_.cells)
      if (c.parent != -1) cell(c.parent, "/cells/parent");
    // Sweep cells first, then verification cells of complete proved sweep cells.
    for (std::size_t i = 0; i < run_.cells.size(); ++i) {
      const CellState& c = run_.cells[i];
      if (c.role == CellRole::Sweep) {
        if (i != sweep_cells_++) throw h5::LayoutError("'/cells/role': a sweep cell after a verification cell");
        continue;
      }
      const CellState& v = sweep_cell(c.verifies, "/cells/verifies");
      const CellStatus needed = c.role == CellRole::Witness ? CellStatus::Boundary : CellStatus::Proved;
      if (!v.complete || v.status != needed)
        throw h5::LayoutError("'/cells/verifies': cell " + std::to_string(c.verifies) +
                              (c.role == CellRole::Witness ? " is no boundary leaf" : " is not proved"));
    }
  }

  void read_verify() {
    VerifyColumns verify;
    verify.read(f_, "/verify");
    for (std::size_t i = 0; i < verify.size(); ++i) {
      run_.verified.push_back(verify.at(i, CellRole::Verification));
      sweep_cell(run_.verified.back().cell, "/verify/cell");
    }
    VerifyColumns witness;
    witness.read(f_, "/witness");
    for (std::size_t i = 0; i < witness.size(); ++i) {
      run_.verified.push_back(witness.at(i, CellRole::Witness));
      const CellState& c = sweep_cell(run_.verified.back().cell, "/witness/cell");
      const bool searched_again = c.retried && !c.complete;  // its witnesses left it unexplained
      if (c.status != CellStatus::Boundary && !searched_again)
        throw h5::LayoutError("'/witness/cell': cell " + std::to_string(run_.verified.back().cell) + " is no boundary leaf");
    }
  }

  void read_results() {
    auto report_of = [&](std::int32_t c, const std::string& table) -> CaseReport& { return cell(c, table).report; };
    CuspColumns cusps;
    cusps.read(f_, "/cusps");
    for (std::size_t i = 0; i < cusps.size(); ++i) report_of(cusps.cell.values[i], "/cusps/cell").cusps.push_back(cusps.at(i));
    NodeColumns nodes;
    nodes.read(f_, "/nodes");
    for (std::size_t i = 0; i < nodes.size(); ++i) report_of(nodes.cell.values[i], "/nodes/cell").nodes.push_back(nodes.at(i));
    UndecidedColumns undecided;
    undecided.read(f_, "/indeterminate");
    undecided.distribute("/indeterminate", report_of);
    InternalMotionColumns motion;
    motion.read(f_, "/internal_motion");
    for (std::size_t i = 0; i < motion.size(); ++i) {
      InternalMotion& im = cell(motion.cell.values[i], "/internal_motion/cell").internal_motion;
      im.lines.push_back(motion.line_at(i));
      im.bands.push_back(motion.band_at(i));
      im.set_aside = im.set_aside || motion.set_aside.values[i] != 0;
      im.proved.push_back(motion.proved.values[i] != 0 ? 1 : 0);
    }
    SingularSetColumns singular;
    singular.read(f_, "/singular_set");
    for (std::size_t i = 0; i < singular.size(); ++i)
      cell(singular.cell.values[i], "/singular_set/cell").singular_set.push_back(singular.joint_at(i));
  }

  void read_sweep() {
    run_.sweep_parameters = split_names(h5::read_string_attribute(f_, "/sweep/params", "names"));
    std::vector<int> swept;
    for (const std::string& name : run_.sweep_parameters) {
      swept.push_back(parameter_index(name));
      if (swept.back() < 0)
        throw h5::LayoutError("'/sweep/params' names an unknown parameter '" + printable(name) + "'");
    }
    SweepColumns sweep(swept);
    sweep.read(f_, "/sweep");
    if (sweep.size() != sweep_cells_)
      throw h5::LayoutError("'/sweep' and the sweep cells of '/cells' have different lengths");
  }

  void read_checkpoint() {
    run_.next_item_id = h5::read_attribute<std::uint64_t>(f_, "/checkpoint", "next_item_id");
    run_.grid_next = h5::read_attribute<std::uint64_t>(f_, "/checkpoint", "grid_next");
    run_.grid_end = h5::read_attribute<std::uint64_t>(f_, "/checkpoint", "grid_end");
    if (run_.grid_next > run_.grid_end)
      throw h5::LayoutError("'/checkpoint': grid_next is past grid_end");
    ItemColumns items;
    items.read(f_, "/checkpoint");
    run_.outstanding = items.all();
    // Work for a finished cell, or an id given twice, would be counted twice on resume.
    std::set<std::uint64_t> ids;
    for (const WorkItem& w : run_.outstanding) {
      if (cell(w.cell, "/checkpoint/items").complete)
        throw h5::LayoutError("'/checkpoint/items' holds work for cell " + std::to_string(w.cell) + ", which is complete");
      if (w.id >= run_.next_item_id || !ids.insert(w.id).second)
        throw h5::LayoutError("'/checkpoint/items' holds item id " + std::to_string(w.id) +
                              " twice or not below next_item_id");
    }

    // The raw results of incomplete cells: the scalars first, then the lists.
    auto collected_of = [&](std::int32_t c, const std::string& table) -> CaseCollector& {
      CellState& s = cell(c, table);
      if (s.complete) throw h5::LayoutError("'" + table + "' holds raw results of cell " + std::to_string(c) + ", which is complete");
      return s.collected;
    };
    CollectorColumns raw;
    raw.read(f_, "/checkpoint/raw");
    for (std::size_t i = 0; i < raw.size(); ++i) collected_of(raw.cell.values[i], "/checkpoint/raw/cell") = raw.at(i);
    CuspColumns cusps;
    cusps.read(f_, "/checkpoint/raw/cusps");
    for (std::size_t i = 0; i < cusps.size(); ++i)
      collected_of(cusps.cell.values[i], "/checkpoint/raw/cusps/cell").cusps.push_back(cusps.at(i));
    BallRootColumns roots;
    roots.read(f_, "/checkpoint/raw/ball_roots");
    for (std::size_t i = 0; i < roots.size(); ++i)
      collected_of(roots.cell.values[i], "/checkpoint/raw/ball_roots/cell").ball_roots.push_back(roots.at(i));
    BallRootColumns pair_roots;
    pair_roots.read(f_, "/checkpoint/raw/pair_roots");
    for (std::size_t i = 0; i < pair_roots.size(); ++i)
      collected_of(pair_roots.cell.values[i], "/checkpoint/raw/pair_roots/cell").pair_roots.push_back(pair_roots.at(i));
    UndecidedColumns undecided;
    undecided.read(f_, "/checkpoint/raw/indeterminate");
    undecided.distribute("/checkpoint/raw/indeterminate", collected_of);
  }

};

// What the status claims must hold: a complete file has no work left.
void check_status(const RunRecord& run) {
  if (run.status != "running" && run.status != "interrupted" && run.status != "complete")
    throw h5::LayoutError("unknown status '" + printable(run.status) + "'");
  if (run.status != "complete") return;
  std::size_t open = 0;
  for (const CellState& c : run.cells) open += c.complete ? 0 : 1;
  if (open > 0 || !run.outstanding.empty() || run.grid_next != run.grid_end)
    throw h5::LayoutError("status is 'complete' but " + std::to_string(open) + " cells, " +
                          std::to_string(run.outstanding.size()) + " work items and " +
                          std::to_string(run.grid_end - run.grid_next) + " grid cells are not done");
}

}  // namespace

RunRecord read_run_file(const std::string& path) {
  h5::silence_errors();
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw FileError(path + ": cannot read: " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw FileError(path + ": is a directory, not a result file");
  // A FIFO or a device would block HDF5 (or never end): only regular files.
  if (!S_ISREG(st.st_mode)) throw FileError(path + ": not a regular file, not a result file");
  if (::access(path.c_str(), R_OK) != 0) throw FileError(path + ": cannot read: " + std::strerror(errno));
  if (H5Fis_hdf5(path.c_str()) <= 0) throw FileError(path + ": not an HDF5 file");
  h5::Handle f = h5::open_file(path);
  if (!f.valid()) throw FileError(path + ": damaged HDF5 file (truncated?): " + h5::last_error());
  try {
    if (!h5::has_attribute(f.get(), "/", "format"))
      throw FileError(path + ": not a thom result file (no 'format' attribute)");
    if (h5::is_variable_string_attribute(f.get(), "/", "format"))
      throw FileError(path + ": not a thom result file of format '" + kFormatName + "' (its 'format' is a "
                      "variable-length string, as in files of format thom-1 and of other writers)");
    const std::string format = h5::read_string_attribute(f.get(), "/", "format");
    if (format != kFormatName)
      throw FileError(path + ": not a thom result file (format '" + printable(format) + "', expected '" +
                      kFormatName + "')");
    if (!h5::has_attribute(f.get(), "/", h5::kDigestAttribute))
      throw FileError(path + ": no content digest (written by a thom older than this one, or not by thom): "
                      "it cannot be trusted for --resume or --merge; run the job again");
    RunRecord run = Reader(f.get()).read();
    // Last, so that a damaged or inconsistent file is named for what is wrong with it.
    const std::string stored = h5::read_string_attribute(f.get(), "/", h5::kDigestAttribute);
    if (h5::content_digest(f.get()) != stored)
      throw FileError(path + ": modified after thom wrote it (its content digest does not match): "
                      "refused, the results and the checkpoint might disagree with its config");
    check_status(run);
    return run;
  } catch (const h5::LayoutError& e) {
    throw FileError(path + ": damaged or incomplete thom result file: " + e.what());
  }
}

}  // namespace thom
