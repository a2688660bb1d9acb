// The result file's layout (io/FORMAT.md) as column groups: each struct holds the
// datasets of one HDF5 group as tables and lists them once, in its `visit` (name, table,
// attributes). Writing, reading back with the shapes declared here, and the check that
// the columns of a group have as many rows, are all derived from that one list.
// result_writer / result_reader map the groups to and from a RunRecord.
#pragma once

#include <cstdint>
#include <initializer_list>
#include <limits>
#include <string>

#include "io/h5_table.hpp"
#include "io/parameter_index.hpp"
#include "io/boundary_witness.hpp"
#include "io/run_record.hpp"

namespace thom {

inline constexpr const char* kFormatName = "thom-2";
inline constexpr const char* kParameterNames = "d2,d3,d4,r2,r3,beta2,beta3";
inline constexpr const char* kReasonMeaning = "0 at precision, 1 degenerate root, 2 on a border, 3 count may change in the cell, 4 internal motion, 5 at the floor, 6 root motion";
inline constexpr const char* kStatusMeaning = "0 proved, 1 boundary, 2 undecided, 3 refined";
inline constexpr const char* kRetriedMeaning =
    "1: a leaf its witnesses left unexplained, searched a second time ([sweep] retry_precision); 0 otherwise";
inline constexpr const char* kCuspProofMeaning =
    "0 cusp boxes hold for the whole cell, 1 count by continuation: cusp boxes of the cell centre";
inline constexpr const char* kBallCoordinates = "m2,m3,r,phi";
inline constexpr const char* kPairCoordinates = "theta2_a,theta3_a,theta2_b,theta3_b";
inline constexpr const char* kProofMeaning = "0 ball system, 1 pair system (3)";
inline constexpr const char* kRoleMeaning = "0 sweep cell (or the single case), 1 verification design, 2 boundary witness";
inline constexpr const char* kVerdictMeaning = "0 agrees, 1 disagrees, 2 inconclusive";
inline constexpr const char* kStatsColumns = "boxes,newton_calls,bisections,excluded,solutions,indeterminate";
inline constexpr const char* kSetAsideMeaning =
    "1: the band was left out of the searches and reported undecided; 0: the band is the line, searched through";

using h5::Table;

/// A string attribute of a dataset.
struct Attr {
  std::string name, value;
};

/// What every group gets from its `visit`: `Group` lists its datasets as
/// `v(name, table, {attributes})`, the name appended to the group's path ("/joint").
/// With `aligned` (the default) every column has one row per record, checked on read.
template <class Group, bool aligned = true>
struct Columns {
  void write(hid_t f, const std::string& path) const {
    Group::visit(self(), [&](const char* name, const auto& table, std::initializer_list<Attr> attrs = {}) {
      const std::string at = path + name;
      h5::write_table(f, at, table);
      for (const Attr& a : attrs) h5::write_attribute(f, at, a.name, a.value);
    });
  }
  /// Throws h5::LayoutError for a missing column, a wrong shape or kind, or (aligned)
  /// columns of different lengths.
  void read(hid_t f, const std::string& path) {
    std::size_t rows = kNone;
    Group::visit(static_cast<Group&>(*this), [&](const char* name, auto& table, std::initializer_list<Attr> = {}) {
      using T = typename std::remove_reference_t<decltype(table)>::value_type;
      table = h5::read_table<T>(f, path + name, table.row_shape);
      if (!aligned) return;
      if (rows != kNone && table.rows() != rows)
        throw h5::LayoutError("the datasets of '" + path + "' have different lengths");
      rows = table.rows();
    });
  }
  /// Rows (records) of an aligned group: those of its first column.
  std::size_t size() const {
    std::size_t rows = kNone;
    Group::visit(self(), [&](const char*, const auto& table, std::initializer_list<Attr> = {}) {
      if (rows == kNone) rows = table.rows();
    });
    return rows == kNone ? 0 : rows;
  }

 private:
  static constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
  const Group& self() const { return static_cast<const Group&>(*this); }
};

/// Cusp records with their cell (/cusps, /checkpoint/raw/cusps).
struct CuspColumns : Columns<CuspColumns> {
  Table<double> joint{{2, 2}}, unique{{2, 2}}, workspace{{2, 2}};
  Table<std::int32_t> cell;
  template <class S, class V>
  static void visit(S& s, V&& v) {
    v("/joint", s.joint), v("/unique", s.unique), v("/workspace", s.workspace), v("/cell", s.cell);
  }

  void add(const CuspRecord& c, std::int32_t in_cell);
  CuspRecord at(std::size_t i) const;
};

/// Node records (/nodes).
struct NodeColumns : Columns<NodeColumns> {
  Table<double> joint{{2, 2, 2}}, workspace{{2, 2}}, ball{{4, 2}};
  Table<std::int8_t> proof;  // 0: ball system, 1: system (3) on a far pair
  Table<std::int32_t> cell;
  template <class S, class V>
  static void visit(S& s, V&& v) {
    v("/joint", s.joint), v("/workspace", s.workspace), v("/ball", s.ball);
    v("/proof", s.proof, {{"meaning", kProofMeaning}});
    v("/cell", s.cell);
  }

  void add(const NodeRecord& n, std::int32_t in_cell);
  NodeRecord at(std::size_t i) const;
};

/// Raw certified ball roots (/checkpoint/raw/ball_roots, /checkpoint/raw/pair_roots).
struct BallRootColumns : Columns<BallRootColumns> {
  Table<double> unique{{4, 2}}, tight{{4, 2}};
  Table<std::int32_t> cell;
  template <class S, class V>
  static void visit(S& s, V&& v) {
    v("/unique", s.unique), v("/tight", s.tight), v("/cell", s.cell);
  }

  void add(const BallRoot& b, std::int32_t in_cell);
  BallRoot at(std::size_t i) const;
};

/// Undecided boxes of one search: the datasets PREFIX, PREFIX_reason, PREFIX_cell of
/// /indeterminate (the group path given is ".../PREFIX").
template <int N>
struct UndecidedKind : Columns<UndecidedKind<N>> {
  Table<double> box{{N, 2}};
  Table<std::int8_t> reason;
  Table<std::int32_t> cell;
  const char* name;                   // "cusp", "node" or "pair", for messages
  const char* coordinates = nullptr;  // attribute of the boxes, if any
  explicit UndecidedKind(const char* search, const char* box_coordinates = nullptr)
      : name(search), coordinates(box_coordinates) {}
  template <class S, class V>
  static void visit(S& s, V&& v) {
    if (s.coordinates) v("", s.box, {{"coordinates", s.coordinates}});
    else v("", s.box);
    v("_reason", s.reason, {{"meaning", kReasonMeaning}});
    v("_cell", s.cell);
  }

  void add(const UndecidedBox<N>& u, std::int32_t in_cell);
  /// Throws h5::LayoutError for an unknown reason.
  UndecidedBox<N> at(std::size_t i) const;
};

/// Undecided boxes of all searches (/indeterminate, /checkpoint/raw/indeterminate):
/// cusp (joint boxes), node (ball boxes) and pair (pairs of joint boxes, system (3)).
struct UndecidedColumns {
  UndecidedKind<2> cusp{"cusp"};
  UndecidedKind<4> node{"node", kBallCoordinates}, pair{"pair", kPairCoordinates};

  /// The undecided boxes of a CaseReport or a CaseCollector (the same three lists).
  template <class Results>
  void add_all(const Results& r, std::int32_t in_cell) {
    for (const auto& u : r.cusp_undecided) cusp.add(u, in_cell);
    for (const auto& u : r.node_undecided) node.add(u, in_cell);
    for (const auto& u : r.pair_undecided) pair.add(u, in_cell);
  }
  /// Each row to the lists of `results_of(cell, dataset)` (a CaseReport& or CaseCollector&).
  template <class F>
  void distribute(const std::string& path, F&& results_of) const {
    for (std::size_t i = 0; i < cusp.size(); ++i)
      results_of(cusp.cell.values[i], path + "/cusp_cell").cusp_undecided.push_back(cusp.at(i));
    for (std::size_t i = 0; i < node.size(); ++i)
      results_of(node.cell.values[i], path + "/node_cell").node_undecided.push_back(node.at(i));
    for (std::size_t i = 0; i < pair.size(); ++i)
      results_of(pair.cell.values[i], path + "/pair_cell").pair_undecided.push_back(pair.at(i));
  }
  void write(hid_t f, const std::string& path) const {
    cusp.write(f, path + "/cusp"), node.write(f, path + "/node"), pair.write(f, path + "/pair");
  }
  void read(hid_t f, const std::string& path) {
    cusp.read(f, path + "/cusp"), node.read(f, path + "/node"), pair.read(f, path + "/pair");
  }
};

/// Internal-motion bands and their lines (/internal_motion).
struct InternalMotionColumns : Columns<InternalMotionColumns> {
  Table<double> joint{{2, 2}}, line{{2}};
  Table<std::int8_t> set_aside, proved;
  Table<std::int32_t> cell;
  template <class S, class V>
  static void visit(S& s, V&& v) {
    v("/joint", s.joint), v("/line", s.line);
    v("/set_aside", s.set_aside, {{"meaning", kSetAsideMeaning}});
    v("/proved", s.proved, {{"meaning", "1: every robot of the cell has a line in this enclosure; 0: some may"}});
    v("/cell", s.cell);
  }

  /// The band spans `theta2` (all of J) and the band's θ3-interval.
  void add(const Interval& theta2, const Interval& band, const Interval& line_theta3, bool band_set_aside,
           bool line_proved, std::int32_t in_cell);
  Interval band_at(std::size_t i) const;
  Interval line_at(std::size_t i) const;
};

/// Boxes covering the singular set and their images (/singular_set).
struct SingularSetColumns : Columns<SingularSetColumns> {
  Table<double> joint{{2, 2}}, workspace{{2, 2}};
  Table<std::int32_t> cell;
  template <class S, class V>
  static void visit(S& s, V&& v) {
    v("/joint", s.joint), v("/workspace", s.workspace), v("/cell", s.cell);
  }

  void add(const Box<2>& joint_box, const Box<2>& image, std::int32_t in_cell);
  Box<2> joint_at(std::size_t i) const;
};

/// One row per cell, single case included (/cells): what a cell is and the scalar part
/// of its resolved report.
struct CellColumns : Columns<CellColumns> {
  Table<double> params{{kParamCount, 2}}, seconds, search_seconds{{2}};  // search: (cusp, node)
  Table<std::int32_t> parent, depth, ball_roots_at_cusps, cusps_without_ball_root;
  Table<std::int8_t> status, complete, searched{{2}}, role, retried;
  Table<std::int32_t> verifies, sample;  // verification cells: the cell verified, the design's index
  Table<std::uint64_t> cusp_stats{{6}}, node_stats{{6}};
  template <class S, class V>
  static void visit(S& s, V&& v) {
    v("/params", s.params, {{"names", kParameterNames}});
    v("/seconds", s.seconds);
    v("/search_seconds", s.search_seconds, {{"columns", "cusps,nodes"}});
    v("/parent", s.parent), v("/depth", s.depth);
    v("/ball_roots_at_cusps", s.ball_roots_at_cusps), v("/cusps_without_ball_root", s.cusps_without_ball_root);
    v("/status", s.status, {{"meaning", kStatusMeaning}});
    v("/complete", s.complete);
    v("/retried", s.retried, {{"meaning", kRetriedMeaning}});
    v("/searched", s.searched,
      {{"columns", "cusps,nodes"},
       {"meaning",
        "0 not searched, 1 searched, 2 by continuation (count proved for the cell, boxes of the centre), "
        "3 given up at the first undecided box or past cell_budget (a sweep cell not proved: no count, no box kept), "
        "4 not searched: the box may straddle the onset of internal motion (no count holds for all of it)"}});
    v("/role", s.role, {{"meaning", kRoleMeaning}});
    v("/verifies", s.verifies), v("/sample", s.sample);
    v("/cusp_stats", s.cusp_stats, {{"columns", kStatsColumns}});
    v("/node_stats", s.node_stats, {{"columns", kStatsColumns}});
  }

  void add(const CellState& c);
  /// Everything but the lists (cusps, nodes, ...), internal motion and raw results.
  /// Throws h5::LayoutError for an unknown status or role.
  CellState at(std::size_t i) const;
};

/// The sweep summary (/sweep), one row per sweep cell. Read back only to be checked.
struct SweepColumns : Columns<SweepColumns> {
  Table<double> params, full_params{{kParamCount, 2}}, seconds;
  Table<std::int32_t> cusps, nodes, parent, depth;
  Table<std::int8_t> internal_motion, status, cusp_proof, retried;
  std::vector<int> swept;  // indices into Parameters::kNames
  template <class S, class V>
  static void visit(S& s, V&& v) {
    v("/params", s.params, {{"names", s.names()}});
    v("/full_params", s.full_params, {{"names", kParameterNames}});
    v("/seconds", s.seconds), v("/cusps", s.cusps), v("/nodes", s.nodes), v("/parent", s.parent);
    v("/depth", s.depth), v("/internal_motion", s.internal_motion);
    v("/status", s.status, {{"meaning", kStatusMeaning}});
    v("/cusp_proof", s.cusp_proof, {{"meaning", kCuspProofMeaning}});
    v("/retried", s.retried, {{"meaning", kRetriedMeaning}});
  }

  explicit SweepColumns(std::vector<int> swept_parameters);
  void add(const CellState& c);
  /// "d3,d4": the swept parameters (attribute `names` of /sweep/params).
  std::string names() const;
};

/// Finished verification designs (/verify), one row per design.
/// The same columns for the boundary witnesses (/witness), whose verdict says only
/// whether the design was fully proved.
struct VerifyColumns : Columns<VerifyColumns> {
  Table<double> params{{kParamCount, 2}}, seconds;
  Table<std::int32_t> cell, sample, cusps, nodes;
  Table<std::int8_t> verdict, internal_motion;
  template <class S, class V>
  static void visit(S& s, V&& v) {
    v("/params", s.params, {{"names", kParameterNames}});
    v("/seconds", s.seconds), v("/cell", s.cell), v("/sample", s.sample), v("/cusps", s.cusps);
    v("/nodes", s.nodes);
    v("/verdict", s.verdict, {{"meaning", kVerdictMeaning}});
    v("/internal_motion", s.internal_motion, {{"meaning", "0 none, 1 the design has internal-motion lines"}});
  }

  void add(const VerifyRecord& v);
  /// Throws h5::LayoutError for an unknown verdict.
  VerifyRecord at(std::size_t i, CellRole role) const;
};

/// Boundary leaves and their certificates (/boundary), one row per leaf with witnesses.
struct BoundaryColumns : Columns<BoundaryColumns> {
  Table<std::int32_t> cell, first, second, proved, drawn;
  Table<std::int8_t> verdict;
  template <class S, class V>
  static void visit(S& s, V&& v) {
    v("/cell", s.cell), v("/first", s.first), v("/second", s.second), v("/proved", s.proved), v("/drawn", s.drawn);
    v("/verdict", s.verdict, {{"meaning", kBoundaryVerdictMeaning}});
  }
  void add(const BoundaryRecord& b);
};

/// Per-rank load balance (/balance); the counters of the donations are attributes of
/// the group.
struct BalanceColumns : Columns<BalanceColumns> {
  Table<std::uint64_t> boxes, items;
  Table<double> busy_seconds, idle_seconds;
  template <class S, class V>
  static void visit(S& s, V&& v) {
    v("/boxes", s.boxes), v("/items", s.items), v("/busy_seconds", s.busy_seconds), v("/idle_seconds", s.idle_seconds);
  }
};
void write_balance(hid_t f, const std::string& group, const Balance& b);
Balance read_balance(hid_t f, const std::string& group);

/// Outstanding work items and their boxes (/checkpoint/items, /checkpoint/boxes): not
/// aligned, an item holds any number of boxes.
struct ItemColumns : Columns<ItemColumns, false> {
  Table<std::uint64_t> items{{4}};  // id, cell, kind, number of boxes
  Table<double> boxes{{kFlatDims, 2}};  // smaller boxes padded with zeros
  template <class S, class V>
  static void visit(S& s, V&& v) {
    v("/items", s.items, {{"columns", "id,cell,kind,boxes"}});
    v("/boxes", s.boxes);
  }

  void add(const WorkItem& w);
  /// Throws h5::LayoutError for rows that do not describe items and their boxes.
  std::vector<WorkItem> all() const;
};

/// The scalar part of the raw results of incomplete cells (/checkpoint/raw).
struct CollectorColumns : Columns<CollectorColumns> {
  Table<std::int32_t> cell;
  Table<std::uint64_t> cusp_stats{{6}}, node_stats{{6}}, items{{2}};  // items: (cusp, node)
  Table<double> seconds{{2}};                                           // (cusp, node)
  template <class S, class V>
  static void visit(S& s, V&& v) {
    v("/cell", s.cell);
    v("/cusp_stats", s.cusp_stats, {{"columns", kStatsColumns}});
    v("/node_stats", s.node_stats, {{"columns", kStatsColumns}});
    v("/items", s.items, {{"columns", "cusps,nodes"}});
    v("/seconds", s.seconds, {{"columns", "cusps,nodes"}});
  }

  void add(const CaseCollector& c, std::int32_t in_cell);
  /// The collector without its lists.
  CaseCollector at(std::size_t i) const;
};

}  // namespace thom
