// The result file's layout (io/FORMAT.md) as column groups: each struct holds the
// datasets of one HDF5 group as tables, writes them and reads them back (checking that
// the columns have the same length). result_writer / result_reader map them to and
// from a RunRecord, so names and shapes are spelled out only here.
#pragma once

#include <string>

#include "io/h5_table.hpp"
#include "io/parameter_index.hpp"
#include "io/run_record.hpp"

namespace thom {

inline constexpr const char* kFormatName = "thom-1";
inline constexpr const char* kParameterNames = "d2,d3,d4,r2,r3,beta2,beta3";
inline constexpr const char* kReasonMeaning = "0 at precision, 1 degenerate root, 2 on a border, 3 count may change in the cell, 4 internal motion";
inline constexpr const char* kStatusMeaning = "0 proved, 1 boundary, 2 undecided, 3 refined";
inline constexpr const char* kCuspProofMeaning =
    "0 cusp boxes hold for the whole cell, 1 count by continuation: cusp boxes of the cell centre";
inline constexpr const char* kBallCoordinates = "m2,m3,r,phi";
inline constexpr const char* kPairCoordinates = "theta2_a,theta3_a,theta2_b,theta3_b";
inline constexpr const char* kProofMeaning = "0 ball system, 1 pair system (3)";
inline constexpr const char* kRoleMeaning = "0 sweep cell (or the single case), 1 verification design";
inline constexpr const char* kVerdictMeaning = "0 agrees, 1 disagrees, 2 inconclusive";
inline constexpr const char* kStatsColumns = "boxes,newton_calls,bisections,excluded,solutions,indeterminate";

using h5::Table;

/// Cusp records with their cell (/cusps, /checkpoint/raw/cusps).
struct CuspColumns {
  Table<double> joint{{2, 2}}, unique{{2, 2}}, workspace{{2, 2}};
  Table<std::int32_t> cell;

  void add(const CuspRecord& c, std::int32_t in_cell);
  std::size_t size() const { return cell.values.size(); }
  CuspRecord at(std::size_t i) const;
  void write(hid_t f, const std::string& group) const;
  void read(hid_t f, const std::string& group);
};

/// Node records (/nodes).
struct NodeColumns {
  Table<double> joint{{2, 2, 2}}, workspace{{2, 2}}, ball{{4, 2}};
  Table<std::int8_t> proof;  // 0: ball system, 1: system (3) on a far pair
  Table<std::int32_t> cell;

  void add(const NodeRecord& n, std::int32_t in_cell);
  std::size_t size() const { return cell.values.size(); }
  NodeRecord at(std::size_t i) const;
  void write(hid_t f, const std::string& group) const;
  void read(hid_t f, const std::string& group);
};

/// Raw certified ball roots (/checkpoint/raw/ball_roots).
struct BallRootColumns {
  Table<double> unique{{4, 2}}, tight{{4, 2}};
  Table<std::int32_t> cell;

  void add(const BallRoot& b, std::int32_t in_cell);
  std::size_t size() const { return cell.values.size(); }
  BallRoot at(std::size_t i) const;
  void write(hid_t f, const std::string& group) const;
  void read(hid_t f, const std::string& group);
};

/// Undecided boxes of all searches (/indeterminate, /checkpoint/raw/indeterminate):
/// cusp (joint boxes), node (ball boxes) and pair (pairs of joint boxes, system (3)).
struct UndecidedColumns {
  Table<double> cusp{{2, 2}}, node{{4, 2}}, pair{{4, 2}};
  Table<std::int8_t> cusp_reason, node_reason, pair_reason;
  Table<std::int32_t> cusp_cell, node_cell, pair_cell;

  void add(const UndecidedBox<2>& u, std::int32_t in_cell);
  void add(const UndecidedBox<4>& u, std::int32_t in_cell);
  void add_pair(const UndecidedBox<4>& u, std::int32_t in_cell);
  UndecidedBox<2> cusp_at(std::size_t i) const;
  UndecidedBox<4> node_at(std::size_t i) const;
  UndecidedBox<4> pair_at(std::size_t i) const;
  void write(hid_t f, const std::string& group) const;
  void read(hid_t f, const std::string& group);
};

/// Internal-motion bands and their lines (/internal_motion).
struct InternalMotionColumns {
  Table<double> joint{{2, 2}}, line{{2}};
  Table<std::int32_t> cell;
  Table<std::int8_t> set_aside;

  /// The band spans `theta2` (all of J) and the band's θ3-interval.
  void add(const Interval& theta2, const Interval& band, const Interval& line_theta3, bool band_set_aside,
           std::int32_t in_cell);
  std::size_t size() const { return cell.values.size(); }
  Interval band_at(std::size_t i) const;
  Interval line_at(std::size_t i) const;
  void write(hid_t f, const std::string& group) const;
  void read(hid_t f, const std::string& group);
};

/// Boxes covering the singular set and their images (/singular_set).
struct SingularSetColumns {
  Table<double> joint{{2, 2}}, workspace{{2, 2}};
  Table<std::int32_t> cell;

  void add(const Box<2>& joint_box, const Box<2>& image, std::int32_t in_cell);
  std::size_t size() const { return cell.values.size(); }
  Box<2> joint_at(std::size_t i) const;
  void write(hid_t f, const std::string& group) const;
  void read(hid_t f, const std::string& group);
};

/// One row per cell, single case included (/cells): what a cell is and the scalar part
/// of its resolved report.
struct CellColumns {
  Table<double> params{{7, 2}}, seconds, search_seconds{{2}};  // search: (cusp, node)
  Table<std::int32_t> parent, depth, ball_roots_at_cusps, cusps_without_ball_root;
  Table<std::int32_t> verifies, sample;  // verification cells: the cell verified, the design's index
  Table<std::int8_t> status, complete, searched{{2}}, role;
  Table<std::uint64_t> cusp_stats{{6}}, node_stats{{6}};

  void add(const CellState& c);
  std::size_t size() const { return parent.values.size(); }
  /// Everything but the lists (cusps, nodes, ...), internal motion and raw results.
  CellState at(std::size_t i) const;
  void write(hid_t f, const std::string& group) const;
  void read(hid_t f, const std::string& group);
};

/// The sweep summary (/sweep), one row per cell. Written only; read back for its names.
struct SweepColumns {
  Table<double> params, full_params{{7, 2}}, seconds;
  Table<std::int32_t> cusps, nodes, parent, depth;
  Table<std::int8_t> internal_motion, status, cusp_proof;
  std::vector<int> swept;  // indices into Parameters::kNames

  explicit SweepColumns(std::vector<int> swept_parameters);
  void add(const CellState& c);
  void write(hid_t f, const std::string& group) const;
};

/// Finished verification designs (/verify), one row per design.
struct VerifyColumns {
  Table<double> params{{7, 2}}, seconds;
  Table<std::int32_t> cell, sample, cusps, nodes;
  Table<std::int8_t> verdict;

  void add(const VerifyRecord& v);
  std::size_t size() const { return cell.values.size(); }
  VerifyRecord at(std::size_t i) const;
  void write(hid_t f, const std::string& group) const;
  void read(hid_t f, const std::string& group);
};

/// Per-rank load balance (/balance), counters of the donations as its attributes.
void write_balance(hid_t f, const std::string& group, const Balance& b);
Balance read_balance(hid_t f, const std::string& group);

/// Outstanding work items and their boxes (/checkpoint/items, /checkpoint/boxes).
struct ItemColumns {
  Table<std::uint64_t> items{{4}};  // id, cell, kind, number of boxes
  Table<double> boxes{{kFlatDims, 2}};  // smaller boxes padded with zeros

  void add(const WorkItem& w);
  std::vector<WorkItem> all() const;
  void write(hid_t f, const std::string& group) const;
  void read(hid_t f, const std::string& group);
};

/// The scalar part of the raw results of incomplete cells (/checkpoint/raw).
struct CollectorColumns {
  Table<std::int32_t> cell;
  Table<std::uint64_t> cusp_stats{{6}}, node_stats{{6}}, items{{2}};  // items: (cusp, node)
  Table<double> seconds{{2}};                                           // (cusp, node)

  void add(const CaseCollector& c, std::int32_t in_cell);
  std::size_t size() const { return cell.values.size(); }
  /// The collector without its lists.
  CaseCollector at(std::size_t i) const;
  void write(hid_t f, const std::string& group) const;
  void read(hid_t f, const std::string& group);
};

}  // namespace thom
