// read_run_file: a RunRecord back from a file written by write_run_file, with every
// check needed to tell a thom file from a foreign, truncated or damaged one.
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <set>

#include "io/collision_layout.hpp"
#include "io/result_file.hpp"
#include "io/result_layout.hpp"

namespace thom {
namespace {

// A value from the file, fit for a one-line message.
std::string printable(const std::string& s) {
  std::string out;
  for (const char c : s.substr(0, 40)) out += (c >= 32 && c < 127) ? c : '?';
  return s.size() > 40 ? out + "..." : out;
}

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
    if (run_.is_sweep) read_sweep_names();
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
      if (!v.complete || v.status != CellStatus::Proved)
        throw h5::LayoutError("'/cells/verifies': cell " + std::to_string(c.verifies) + " is not proved");
    }
  }

  void read_verify() {
    VerifyColumns verify;
    verify.read(f_, "/verify");
    for (std::size_t i = 0; i < verify.size(); ++i) {
      run_.verified.push_back(verify.at(i));
      sweep_cell(run_.verified.back().cell, "/verify/cell");
    }
  }

  void read_results() {
    CuspColumns cusps;
    cusps.read(f_, "/cusps");
    for (std::size_t i = 0; i < cusps.size(); ++i)
      cell(cusps.cell.values[i], "/cusps/cell").report.cusps.push_back(cusps.at(i));
    NodeColumns nodes;
    nodes.read(f_, "/nodes");
    for (std::size_t i = 0; i < nodes.size(); ++i)
      cell(nodes.cell.values[i], "/nodes/cell").report.nodes.push_back(nodes.at(i));
    UndecidedColumns undecided;
    undecided.read(f_, "/indeterminate");
    for (std::size_t i = 0; i < undecided.cusp_cell.rows(); ++i)
      cell(undecided.cusp_cell.values[i], "/indeterminate/cusp_cell").report.cusp_undecided.push_back(undecided.cusp_at(i));
    for (std::size_t i = 0; i < undecided.node_cell.rows(); ++i)
      cell(undecided.node_cell.values[i], "/indeterminate/node_cell").report.node_undecided.push_back(undecided.node_at(i));
    for (std::size_t i = 0; i < undecided.pair_cell.rows(); ++i)
      cell(undecided.pair_cell.values[i], "/indeterminate/pair_cell").report.pair_undecided.push_back(undecided.pair_at(i));
    InternalMotionColumns motion;
    motion.read(f_, "/internal_motion");
    for (std::size_t i = 0; i < motion.size(); ++i) {
      InternalMotion& im = cell(motion.cell.values[i], "/internal_motion/cell").internal_motion;
      im.lines.push_back(motion.line_at(i));
      im.bands.push_back(motion.band_at(i));
      im.set_aside = im.set_aside || motion.set_aside.values[i] != 0;
    }
    SingularSetColumns singular;
    singular.read(f_, "/singular_set");
    for (std::size_t i = 0; i < singular.size(); ++i)
      cell(singular.cell.values[i], "/singular_set/cell").singular_set.push_back(singular.joint_at(i));
  }

  void read_sweep_names() {
    run_.sweep_parameters = split_names(h5::read_string_attribute(f_, "/sweep/params", "names"));
    for (const std::string& name : run_.sweep_parameters)
      if (parameter_index(name) < 0)
        throw h5::LayoutError("'/sweep/params' names an unknown parameter '" + printable(name) + "'");
    const auto params =
        h5::read_table<double>(f_, "/sweep/params", {static_cast<hsize_t>(run_.sweep_parameters.size()), 2});
    if (params.rows() != sweep_cells_)
      throw h5::LayoutError("'/sweep/params' and the sweep cells of '/cells' have different lengths");
  }

  void read_checkpoint() {
    run_.next_item_id = h5::read_attribute<std::uint64_t>(f_, "/checkpoint", "next_item_id");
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
    CollectorColumns raw;
    raw.read(f_, "/checkpoint/raw");
    for (std::size_t i = 0; i < raw.size(); ++i) cell(raw.cell.values[i], "/checkpoint/raw/cell").collected = raw.at(i);
    CuspColumns cusps;
    cusps.read(f_, "/checkpoint/raw/cusps");
    for (std::size_t i = 0; i < cusps.size(); ++i)
      cell(cusps.cell.values[i], "/checkpoint/raw/cusps/cell").collected.cusps.push_back(cusps.at(i));
    BallRootColumns roots;
    roots.read(f_, "/checkpoint/raw/ball_roots");
    for (std::size_t i = 0; i < roots.size(); ++i)
      cell(roots.cell.values[i], "/checkpoint/raw/ball_roots/cell").collected.ball_roots.push_back(roots.at(i));
    BallRootColumns pair_roots;
    pair_roots.read(f_, "/checkpoint/raw/pair_roots");
    for (std::size_t i = 0; i < pair_roots.size(); ++i)
      cell(pair_roots.cell.values[i], "/checkpoint/raw/pair_roots/cell").collected.pair_roots.push_back(pair_roots.at(i));
    UndecidedColumns undecided;
    undecided.read(f_, "/checkpoint/raw/indeterminate");
    for (std::size_t i = 0; i < undecided.cusp_cell.rows(); ++i)
      cell(undecided.cusp_cell.values[i], "/checkpoint/raw/indeterminate/cusp_cell")
          .collected.cusp_undecided.push_back(undecided.cusp_at(i));
    for (std::size_t i = 0; i < undecided.node_cell.rows(); ++i)
      cell(undecided.node_cell.values[i], "/checkpoint/raw/indeterminate/node_cell")
          .collected.node_undecided.push_back(undecided.node_at(i));
    for (std::size_t i = 0; i < undecided.pair_cell.rows(); ++i)
      cell(undecided.pair_cell.values[i], "/checkpoint/raw/indeterminate/pair_cell")
          .collected.pair_undecided.push_back(undecided.pair_at(i));
  }
};

}  // namespace

RunRecord read_run_file(const std::string& path) {
  h5::silence_errors();
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0) throw FileError(path + ": cannot read: " + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw FileError(path + ": is a directory, not a result file");
  if (::access(path.c_str(), R_OK) != 0) throw FileError(path + ": cannot read: " + std::strerror(errno));
  if (H5Fis_hdf5(path.c_str()) <= 0) throw FileError(path + ": not an HDF5 file");
  h5::Handle f = h5::open_file(path);
  if (!f.valid()) throw FileError(path + ": damaged HDF5 file (truncated?): " + h5::last_error());
  try {
    if (!h5::has_attribute(f.get(), "/", "format"))
      throw FileError(path + ": not a thom result file (no 'format' attribute)");
    const std::string format = h5::read_string_attribute(f.get(), "/", "format");
    if (format != kFormatName)
      throw FileError(path + ": not a thom result file (format '" + printable(format) + "', expected '" +
                      kFormatName + "')");
    return Reader(f.get()).read();
  } catch (const h5::LayoutError& e) {
    throw FileError(path + ": damaged or incomplete thom result file: " + e.what());
  }
}

}  // namespace thom
