#include "io/result_layout.hpp"

#include <initializer_list>

namespace thom {
namespace {

void put(Table<double>& t, const Interval& x) {
  t.values.push_back(lo(x));
  t.values.push_back(hi(x));
}
template <int N>
void put(Table<double>& t, const Box<N>& b) {
  for (int i = 0; i < N; ++i) put(t, b(i));
}
template <class T, class V>
void put_value(Table<T>& t, V v) {
  t.values.push_back(static_cast<T>(v));
}
void put(Table<std::uint64_t>& t, const SearchStats& s) {
  for (const std::uint64_t v : {s.boxes, s.newton_calls, s.bisections, s.excluded, s.solutions, s.indeterminate})
    t.values.push_back(v);
}

// Bounds stored by put(): a pair (lo, hi) makes the interval without any rounding.
Interval interval_at(const double* p) { return Interval(p[0], p[1], true); }
template <int N>
Box<N> box_at(const double* p) {
  Box<N> b;
  for (int i = 0; i < N; ++i) b(i) = interval_at(p + 2 * i);
  return b;
}
SearchStats stats_at(const std::uint64_t* p) {
  SearchStats s;
  s.boxes = p[0], s.newton_calls = p[1], s.bisections = p[2];
  s.excluded = p[3], s.solutions = p[4], s.indeterminate = p[5];
  return s;
}

void same_rows(const std::string& group, std::initializer_list<std::size_t> rows) {
  for (const std::size_t r : rows)
    if (r != *rows.begin()) throw h5::LayoutError("the datasets of '" + group + "' have different lengths");
}

Undecided reason_at(const std::string& path, std::int8_t r) {
  if (r < 0 || r > static_cast<int>(Undecided::InternalMotion)) throw h5::LayoutError("'" + path + "' holds an unknown reason " + std::to_string(r));
  return static_cast<Undecided>(r);
}

}  // namespace

// ---- cusps

void CuspColumns::add(const CuspRecord& c, std::int32_t in_cell) {
  put<2>(joint, c.tight);
  put<2>(unique, c.unique);
  put<2>(workspace, c.workspace);
  put_value(cell, in_cell);
}
CuspRecord CuspColumns::at(std::size_t i) const {
  return {box_at<2>(unique.row(i)), box_at<2>(joint.row(i)), box_at<2>(workspace.row(i))};
}
void CuspColumns::write(hid_t f, const std::string& g) const {
  h5::write_table(f, g + "/joint", joint);
  h5::write_table(f, g + "/unique", unique);
  h5::write_table(f, g + "/workspace", workspace);
  h5::write_table(f, g + "/cell", cell);
}
void CuspColumns::read(hid_t f, const std::string& g) {
  joint = h5::read_table<double>(f, g + "/joint", {2, 2});
  unique = h5::read_table<double>(f, g + "/unique", {2, 2});
  workspace = h5::read_table<double>(f, g + "/workspace", {2, 2});
  cell = h5::read_table<std::int32_t>(f, g + "/cell", {});
  same_rows(g, {joint.rows(), unique.rows(), workspace.rows(), cell.rows()});
}

// ---- nodes

void NodeColumns::add(const NodeRecord& n, std::int32_t in_cell) {
  put<2>(joint, n.first);
  put<2>(joint, n.second);
  put<2>(workspace, n.workspace);
  put<4>(ball, n.ball);
  put_value(proof, static_cast<std::int8_t>(n.proved_by_pair ? 1 : 0));
  put_value(cell, in_cell);
}
NodeRecord NodeColumns::at(std::size_t i) const {
  if (proof.values[i] != 0 && proof.values[i] != 1)
    throw h5::LayoutError("'/nodes/proof' row " + std::to_string(i) + " is neither 0 nor 1");
  return {box_at<2>(joint.row(i)), box_at<2>(joint.row(i) + 4), box_at<2>(workspace.row(i)),
          box_at<4>(ball.row(i)), proof.values[i] == 1};
}
void NodeColumns::write(hid_t f, const std::string& g) const {
  h5::write_table(f, g + "/joint", joint);
  h5::write_table(f, g + "/workspace", workspace);
  h5::write_table(f, g + "/ball", ball);
  h5::write_table(f, g + "/proof", proof);
  h5::write_attribute(f, g + "/proof", "meaning", kProofMeaning);
  h5::write_table(f, g + "/cell", cell);
}
void NodeColumns::read(hid_t f, const std::string& g) {
  joint = h5::read_table<double>(f, g + "/joint", {2, 2, 2});
  workspace = h5::read_table<double>(f, g + "/workspace", {2, 2});
  ball = h5::read_table<double>(f, g + "/ball", {4, 2});
  proof = h5::read_table<std::int8_t>(f, g + "/proof", {});
  cell = h5::read_table<std::int32_t>(f, g + "/cell", {});
  same_rows(g, {joint.rows(), workspace.rows(), ball.rows(), proof.rows(), cell.rows()});
}

// ---- ball roots

void BallRootColumns::add(const BallRoot& b, std::int32_t in_cell) {
  put<4>(unique, b.unique);
  put<4>(tight, b.tight);
  put_value(cell, in_cell);
}
BallRoot BallRootColumns::at(std::size_t i) const { return {box_at<4>(unique.row(i)), box_at<4>(tight.row(i))}; }
void BallRootColumns::write(hid_t f, const std::string& g) const {
  h5::write_table(f, g + "/unique", unique);
  h5::write_table(f, g + "/tight", tight);
  h5::write_table(f, g + "/cell", cell);
}
void BallRootColumns::read(hid_t f, const std::string& g) {
  unique = h5::read_table<double>(f, g + "/unique", {4, 2});
  tight = h5::read_table<double>(f, g + "/tight", {4, 2});
  cell = h5::read_table<std::int32_t>(f, g + "/cell", {});
  same_rows(g, {unique.rows(), tight.rows(), cell.rows()});
}

// ---- undecided boxes

void UndecidedColumns::add(const UndecidedBox<2>& u, std::int32_t in_cell) {
  put<2>(cusp, u.box);
  put_value(cusp_reason, static_cast<int>(u.why));
  put_value(cusp_cell, in_cell);
}
void UndecidedColumns::add(const UndecidedBox<4>& u, std::int32_t in_cell) {
  put<4>(node, u.box);
  put_value(node_reason, static_cast<int>(u.why));
  put_value(node_cell, in_cell);
}
void UndecidedColumns::add_pair(const UndecidedBox<4>& u, std::int32_t in_cell) {
  put<4>(pair, u.box);
  put_value(pair_reason, static_cast<int>(u.why));
  put_value(pair_cell, in_cell);
}
UndecidedBox<4> UndecidedColumns::pair_at(std::size_t i) const {
  return {box_at<4>(pair.row(i)), reason_at("pair_reason", pair_reason.values[i])};
}
UndecidedBox<2> UndecidedColumns::cusp_at(std::size_t i) const {
  return {box_at<2>(cusp.row(i)), reason_at("cusp_reason", cusp_reason.values[i])};
}
UndecidedBox<4> UndecidedColumns::node_at(std::size_t i) const {
  return {box_at<4>(node.row(i)), reason_at("node_reason", node_reason.values[i])};
}
void UndecidedColumns::write(hid_t f, const std::string& g) const {
  h5::write_table(f, g + "/cusp", cusp);
  h5::write_table(f, g + "/cusp_reason", cusp_reason);
  h5::write_table(f, g + "/cusp_cell", cusp_cell);
  h5::write_table(f, g + "/node", node);
  h5::write_table(f, g + "/node_reason", node_reason);
  h5::write_table(f, g + "/node_cell", node_cell);
  h5::write_table(f, g + "/pair", pair);
  h5::write_table(f, g + "/pair_reason", pair_reason);
  h5::write_table(f, g + "/pair_cell", pair_cell);
  h5::write_attribute(f, g + "/cusp_reason", "meaning", kReasonMeaning);
  h5::write_attribute(f, g + "/node_reason", "meaning", kReasonMeaning);
  h5::write_attribute(f, g + "/pair_reason", "meaning", kReasonMeaning);
  h5::write_attribute(f, g + "/node", "coordinates", kBallCoordinates);
  h5::write_attribute(f, g + "/pair", "coordinates", kPairCoordinates);
}
void UndecidedColumns::read(hid_t f, const std::string& g) {
  cusp = h5::read_table<double>(f, g + "/cusp", {2, 2});
  cusp_reason = h5::read_table<std::int8_t>(f, g + "/cusp_reason", {});
  cusp_cell = h5::read_table<std::int32_t>(f, g + "/cusp_cell", {});
  node = h5::read_table<double>(f, g + "/node", {4, 2});
  node_reason = h5::read_table<std::int8_t>(f, g + "/node_reason", {});
  node_cell = h5::read_table<std::int32_t>(f, g + "/node_cell", {});
  pair = h5::read_table<double>(f, g + "/pair", {4, 2});
  pair_reason = h5::read_table<std::int8_t>(f, g + "/pair_reason", {});
  pair_cell = h5::read_table<std::int32_t>(f, g + "/pair_cell", {});
  same_rows(g + " (cusp)", {cusp.rows(), cusp_reason.rows(), cusp_cell.rows()});
  same_rows(g + " (node)", {node.rows(), node_reason.rows(), node_cell.rows()});
  same_rows(g + " (pair)", {pair.rows(), pair_reason.rows(), pair_cell.rows()});
}

// ---- internal motion

void InternalMotionColumns::add(const Interval& theta2, const Interval& band, const Interval& line_theta3,
                                bool band_set_aside, std::int32_t in_cell) {
  put(joint, theta2);
  put(joint, band);
  put(line, line_theta3);
  put_value(set_aside, band_set_aside ? 1 : 0);
  put_value(cell, in_cell);
}
Interval InternalMotionColumns::band_at(std::size_t i) const { return interval_at(joint.row(i) + 2); }
Interval InternalMotionColumns::line_at(std::size_t i) const { return interval_at(line.row(i)); }
void InternalMotionColumns::write(hid_t f, const std::string& g) const {
  h5::write_table(f, g + "/joint", joint);
  h5::write_table(f, g + "/line", line);
  h5::write_table(f, g + "/set_aside", set_aside);
  h5::write_table(f, g + "/cell", cell);
  h5::write_attribute(f, g + "/set_aside", "meaning",
                      "1: the band was left out of the searches and reported undecided; 0: the band is the line, searched through");
}
void InternalMotionColumns::read(hid_t f, const std::string& g) {
  joint = h5::read_table<double>(f, g + "/joint", {2, 2});
  line = h5::read_table<double>(f, g + "/line", {2});
  set_aside = h5::read_table<std::int8_t>(f, g + "/set_aside", {});
  cell = h5::read_table<std::int32_t>(f, g + "/cell", {});
  same_rows(g, {joint.rows(), line.rows(), set_aside.rows(), cell.rows()});
}

// ---- singular set

void SingularSetColumns::add(const Box<2>& joint_box, const Box<2>& image, std::int32_t in_cell) {
  put<2>(joint, joint_box);
  put<2>(workspace, image);
  put_value(cell, in_cell);
}
Box<2> SingularSetColumns::joint_at(std::size_t i) const { return box_at<2>(joint.row(i)); }
void SingularSetColumns::write(hid_t f, const std::string& g) const {
  h5::write_table(f, g + "/joint", joint);
  h5::write_table(f, g + "/workspace", workspace);
  h5::write_table(f, g + "/cell", cell);
}
void SingularSetColumns::read(hid_t f, const std::string& g) {
  joint = h5::read_table<double>(f, g + "/joint", {2, 2});
  workspace = h5::read_table<double>(f, g + "/workspace", {2, 2});
  cell = h5::read_table<std::int32_t>(f, g + "/cell", {});
  same_rows(g, {joint.rows(), workspace.rows(), cell.rows()});
}

// ---- cells

void CellColumns::add(const CellState& c) {
  for (int p = 0; p < 7; ++p) put(params, c.params[p]);
  put_value(seconds, c.seconds);
  put_value(search_seconds, c.report.cusp_seconds);
  put_value(search_seconds, c.report.node_seconds);
  put_value(parent, c.parent);
  put_value(depth, c.depth);
  put_value(ball_roots_at_cusps, c.report.ball_roots_at_cusps);
  put_value(cusps_without_ball_root, c.report.cusps_without_ball_root);
  put_value(status, static_cast<int>(c.status));
  put_value(complete, c.complete ? 1 : 0);
  put_value(searched, c.report.cusps_searched ? (c.report.cusps_at_centre ? 2 : 1) : 0);
  put_value(searched, c.report.nodes_searched ? 1 : 0);
  put_value(role, static_cast<int>(c.role));
  put_value(verifies, c.verifies);
  put_value(sample, c.sample);
  put(cusp_stats, c.report.cusp_stats);
  put(node_stats, c.report.node_stats);
}
CellState CellColumns::at(std::size_t i) const {
  CellState c;
  for (int p = 0; p < 7; ++p) c.params[p] = interval_at(params.row(i) + 2 * p);
  c.seconds = seconds.values[i];
  c.report.cusp_seconds = search_seconds.row(i)[0];
  c.report.node_seconds = search_seconds.row(i)[1];
  c.parent = parent.values[i];
  c.depth = depth.values[i];
  c.report.ball_roots_at_cusps = ball_roots_at_cusps.values[i];
  c.report.cusps_without_ball_root = cusps_without_ball_root.values[i];
  const int s = status.values[i];
  if (s < 0 || s > 3) throw h5::LayoutError("'/cells/status' holds an unknown status " + std::to_string(s));
  c.status = static_cast<CellStatus>(s);
  c.complete = complete.values[i] != 0;
  c.report.cusps_searched = searched.row(i)[0] != 0;
  c.report.cusps_at_centre = searched.row(i)[0] == 2;
  c.report.nodes_searched = searched.row(i)[1] != 0;
  const int r = role.values[i];
  if (r < 0 || r > 1) throw h5::LayoutError("'/cells/role' holds an unknown role " + std::to_string(r));
  c.role = static_cast<CellRole>(r);
  c.verifies = verifies.values[i];
  c.sample = sample.values[i];
  c.report.cusp_stats = stats_at(cusp_stats.row(i));
  c.report.node_stats = stats_at(node_stats.row(i));
  return c;
}
void CellColumns::write(hid_t f, const std::string& g) const {
  h5::write_table(f, g + "/params", params);
  h5::write_table(f, g + "/seconds", seconds);
  h5::write_table(f, g + "/search_seconds", search_seconds);
  h5::write_table(f, g + "/parent", parent);
  h5::write_table(f, g + "/depth", depth);
  h5::write_table(f, g + "/ball_roots_at_cusps", ball_roots_at_cusps);
  h5::write_table(f, g + "/cusps_without_ball_root", cusps_without_ball_root);
  h5::write_table(f, g + "/status", status);
  h5::write_table(f, g + "/complete", complete);
  h5::write_table(f, g + "/searched", searched);
  h5::write_table(f, g + "/role", role);
  h5::write_table(f, g + "/verifies", verifies);
  h5::write_table(f, g + "/sample", sample);
  h5::write_table(f, g + "/cusp_stats", cusp_stats);
  h5::write_table(f, g + "/node_stats", node_stats);
  h5::write_attribute(f, g + "/params", "names", kParameterNames);
  h5::write_attribute(f, g + "/status", "meaning", kStatusMeaning);
  h5::write_attribute(f, g + "/role", "meaning", kRoleMeaning);
  h5::write_attribute(f, g + "/cusp_stats", "columns", kStatsColumns);
  h5::write_attribute(f, g + "/node_stats", "columns", kStatsColumns);
  h5::write_attribute(f, g + "/searched", "columns", "cusps,nodes");
  h5::write_attribute(f, g + "/searched", "meaning", "0 not searched, 1 searched, 2 cusps by continuation (boxes of the centre)");
  h5::write_attribute(f, g + "/search_seconds", "columns", "cusps,nodes");
}
void CellColumns::read(hid_t f, const std::string& g) {
  params = h5::read_table<double>(f, g + "/params", {7, 2});
  seconds = h5::read_table<double>(f, g + "/seconds", {});
  search_seconds = h5::read_table<double>(f, g + "/search_seconds", {2});
  parent = h5::read_table<std::int32_t>(f, g + "/parent", {});
  depth = h5::read_table<std::int32_t>(f, g + "/depth", {});
  ball_roots_at_cusps = h5::read_table<std::int32_t>(f, g + "/ball_roots_at_cusps", {});
  cusps_without_ball_root = h5::read_table<std::int32_t>(f, g + "/cusps_without_ball_root", {});
  status = h5::read_table<std::int8_t>(f, g + "/status", {});
  complete = h5::read_table<std::int8_t>(f, g + "/complete", {});
  searched = h5::read_table<std::int8_t>(f, g + "/searched", {2});
  role = h5::read_table<std::int8_t>(f, g + "/role", {});
  verifies = h5::read_table<std::int32_t>(f, g + "/verifies", {});
  sample = h5::read_table<std::int32_t>(f, g + "/sample", {});
  cusp_stats = h5::read_table<std::uint64_t>(f, g + "/cusp_stats", {6});
  node_stats = h5::read_table<std::uint64_t>(f, g + "/node_stats", {6});
  same_rows(g, {params.rows(), seconds.rows(), search_seconds.rows(), parent.rows(), depth.rows(),
                ball_roots_at_cusps.rows(), cusps_without_ball_root.rows(), status.rows(), complete.rows(),
                searched.rows(), role.rows(), verifies.rows(), sample.rows(), cusp_stats.rows(), node_stats.rows()});
}

// ---- sweep summary

SweepColumns::SweepColumns(std::vector<int> swept_parameters)
    : params({static_cast<hsize_t>(swept_parameters.size()), 2}), swept(std::move(swept_parameters)) {}

void SweepColumns::add(const CellState& c) {
  for (const int p : swept) put(params, c.params[p]);
  for (int p = 0; p < 7; ++p) put(full_params, c.params[p]);
  put_value(seconds, c.seconds);
  // Counts exist only for resolved cells and searches that ran; -1 otherwise.
  put_value(cusps, c.complete && c.report.cusps_searched ? static_cast<std::int32_t>(c.report.cusps.size()) : -1);
  put_value(nodes, c.complete && c.report.nodes_searched ? static_cast<std::int32_t>(c.report.nodes.size()) : -1);
  put_value(parent, c.parent);
  put_value(depth, c.depth);
  put_value(internal_motion, c.internal_motion.lines.empty() ? 0 : 1);
  put_value(cusp_proof, c.report.cusps_at_centre ? 1 : 0);
  put_value(status, static_cast<int>(c.status));
}
void SweepColumns::write(hid_t f, const std::string& g) const {
  h5::write_table(f, g + "/params", params);
  h5::write_table(f, g + "/full_params", full_params);
  h5::write_table(f, g + "/seconds", seconds);
  h5::write_table(f, g + "/cusps", cusps);
  h5::write_table(f, g + "/nodes", nodes);
  h5::write_table(f, g + "/parent", parent);
  h5::write_table(f, g + "/depth", depth);
  h5::write_table(f, g + "/internal_motion", internal_motion);
  h5::write_table(f, g + "/status", status);
  h5::write_table(f, g + "/cusp_proof", cusp_proof);
  h5::write_attribute(f, g + "/cusp_proof", "meaning", kCuspProofMeaning);
  std::string names;
  for (const int p : swept) names += (names.empty() ? "" : ",") + std::string(Parameters::kNames[p]);
  h5::write_attribute(f, g + "/params", "names", names);
  h5::write_attribute(f, g + "/full_params", "names", kParameterNames);
  h5::write_attribute(f, g + "/status", "meaning", kStatusMeaning);
}

// ---- verification designs

void VerifyColumns::add(const VerifyRecord& v) {
  for (int p = 0; p < 7; ++p) put(params, v.design[p]);
  put_value(seconds, v.seconds);
  put_value(cell, v.cell);
  put_value(sample, v.sample);
  put_value(cusps, v.cusps);
  put_value(nodes, v.nodes);
  put_value(verdict, static_cast<int>(v.verdict));
}
VerifyRecord VerifyColumns::at(std::size_t i) const {
  VerifyRecord v;
  for (int p = 0; p < 7; ++p) v.design[p] = interval_at(params.row(i) + 2 * p);
  v.seconds = seconds.values[i];
  v.cell = cell.values[i];
  v.sample = sample.values[i];
  v.cusps = cusps.values[i];
  v.nodes = nodes.values[i];
  const int d = verdict.values[i];
  if (d < 0 || d > 2) throw h5::LayoutError("'/verify/verdict' holds an unknown verdict " + std::to_string(d));
  v.verdict = static_cast<Verdict>(d);
  return v;
}
void VerifyColumns::write(hid_t f, const std::string& g) const {
  h5::write_table(f, g + "/params", params);
  h5::write_table(f, g + "/seconds", seconds);
  h5::write_table(f, g + "/cell", cell);
  h5::write_table(f, g + "/sample", sample);
  h5::write_table(f, g + "/cusps", cusps);
  h5::write_table(f, g + "/nodes", nodes);
  h5::write_table(f, g + "/verdict", verdict);
  h5::write_attribute(f, g + "/params", "names", kParameterNames);
  h5::write_attribute(f, g + "/verdict", "meaning", kVerdictMeaning);
}
void VerifyColumns::read(hid_t f, const std::string& g) {
  params = h5::read_table<double>(f, g + "/params", {7, 2});
  seconds = h5::read_table<double>(f, g + "/seconds", {});
  cell = h5::read_table<std::int32_t>(f, g + "/cell", {});
  sample = h5::read_table<std::int32_t>(f, g + "/sample", {});
  cusps = h5::read_table<std::int32_t>(f, g + "/cusps", {});
  nodes = h5::read_table<std::int32_t>(f, g + "/nodes", {});
  verdict = h5::read_table<std::int8_t>(f, g + "/verdict", {});
  same_rows(g, {params.rows(), seconds.rows(), cell.rows(), sample.rows(), cusps.rows(), nodes.rows(), verdict.rows()});
}

// ---- balance

void write_balance(hid_t f, const std::string& g, const Balance& b) {
  Table<std::uint64_t> boxes_, items_;
  Table<double> busy, idle;
  for (const RankBalance& r : b.ranks) {
    put_value(boxes_, r.boxes);
    put_value(items_, r.items);
    put_value(busy, r.busy_seconds);
    put_value(idle, r.idle_seconds);
  }
  h5::write_table(f, g + "/boxes", boxes_);
  h5::write_table(f, g + "/items", items_);
  h5::write_table(f, g + "/busy_seconds", busy);
  h5::write_table(f, g + "/idle_seconds", idle);
  h5::write_attribute(f, g, "requests", b.requests);
  h5::write_attribute(f, g, "donations", b.donations);
  h5::write_attribute(f, g, "donated_boxes", b.donated_boxes);
}
Balance read_balance(hid_t f, const std::string& g) {
  const auto boxes_ = h5::read_table<std::uint64_t>(f, g + "/boxes", {});
  const auto items_ = h5::read_table<std::uint64_t>(f, g + "/items", {});
  const auto busy = h5::read_table<double>(f, g + "/busy_seconds", {});
  const auto idle = h5::read_table<double>(f, g + "/idle_seconds", {});
  same_rows(g, {boxes_.rows(), items_.rows(), busy.rows(), idle.rows()});
  Balance b;
  for (std::size_t i = 0; i < boxes_.rows(); ++i)
    b.ranks.push_back({boxes_.values[i], items_.values[i], busy.values[i], idle.values[i]});
  b.requests = h5::read_attribute<std::uint64_t>(f, g, "requests");
  b.donations = h5::read_attribute<std::uint64_t>(f, g, "donations");
  b.donated_boxes = h5::read_attribute<std::uint64_t>(f, g, "donated_boxes");
  return b;
}

// ---- outstanding work items

void ItemColumns::add(const WorkItem& w) {
  put_value(items, w.id);
  // The cell as its 32-bit pattern, so that reading it back is exact for any value.
  put_value(items, static_cast<std::uint32_t>(w.cell));
  put_value(items, static_cast<int>(w.kind));
  put_value(items, w.boxes.size());
  for (const FlatBox& b : w.boxes) boxes.values.insert(boxes.values.end(), b.begin(), b.end());
}
std::vector<WorkItem> ItemColumns::all() const {
  std::vector<WorkItem> out;
  std::size_t next_box = 0;
  for (std::size_t i = 0; i < items.rows(); ++i) {
    const std::uint64_t* r = items.row(i);
    if (r[1] > 0xffffffffu || r[2] > static_cast<std::uint64_t>(SearchKind::Collision) || r[3] > boxes.rows() - next_box)
      throw h5::LayoutError("'/checkpoint/items' row " + std::to_string(i) + " is inconsistent");
    WorkItem w;
    w.id = r[0];
    w.cell = static_cast<std::int32_t>(static_cast<std::uint32_t>(r[1]));
    w.kind = static_cast<SearchKind>(r[2]);
    for (std::uint64_t k = 0; k < r[3]; ++k, ++next_box) {
      FlatBox b;
      std::copy(boxes.row(next_box), boxes.row(next_box) + 8, b.begin());
      w.boxes.push_back(b);
    }
    out.push_back(std::move(w));
  }
  if (next_box != boxes.rows())
    throw h5::LayoutError("'/checkpoint/boxes' holds boxes that belong to no item");
  return out;
}
void ItemColumns::write(hid_t f, const std::string& g) const {
  h5::write_table(f, g + "/items", items);
  h5::write_table(f, g + "/boxes", boxes);
  h5::write_attribute(f, g + "/items", "columns", "id,cell,kind,boxes");
}
void ItemColumns::read(hid_t f, const std::string& g) {
  items = h5::read_table<std::uint64_t>(f, g + "/items", {4});
  boxes = h5::read_table<double>(f, g + "/boxes", {4, 2});
}

// ---- raw collector scalars

void CollectorColumns::add(const CaseCollector& c, std::int32_t in_cell) {
  put_value(cell, in_cell);
  put(cusp_stats, c.cusp_stats);
  put(node_stats, c.node_stats);
  put_value(items, c.cusp_items);
  put_value(items, c.node_items);
  put_value(seconds, c.cusp_seconds);
  put_value(seconds, c.node_seconds);
}
CaseCollector CollectorColumns::at(std::size_t i) const {
  CaseCollector c;
  c.cusp_stats = stats_at(cusp_stats.row(i));
  c.node_stats = stats_at(node_stats.row(i));
  c.cusp_items = items.row(i)[0];
  c.node_items = items.row(i)[1];
  c.cusp_seconds = seconds.row(i)[0];
  c.node_seconds = seconds.row(i)[1];
  return c;
}
void CollectorColumns::write(hid_t f, const std::string& g) const {
  h5::write_table(f, g + "/cell", cell);
  h5::write_table(f, g + "/cusp_stats", cusp_stats);
  h5::write_table(f, g + "/node_stats", node_stats);
  h5::write_table(f, g + "/items", items);
  h5::write_table(f, g + "/seconds", seconds);
  h5::write_attribute(f, g + "/cusp_stats", "columns", kStatsColumns);
  h5::write_attribute(f, g + "/node_stats", "columns", kStatsColumns);
  h5::write_attribute(f, g + "/items", "columns", "cusps,nodes");
  h5::write_attribute(f, g + "/seconds", "columns", "cusps,nodes");
}
void CollectorColumns::read(hid_t f, const std::string& g) {
  cell = h5::read_table<std::int32_t>(f, g + "/cell", {});
  cusp_stats = h5::read_table<std::uint64_t>(f, g + "/cusp_stats", {6});
  node_stats = h5::read_table<std::uint64_t>(f, g + "/node_stats", {6});
  items = h5::read_table<std::uint64_t>(f, g + "/items", {2});
  seconds = h5::read_table<double>(f, g + "/seconds", {2});
  same_rows(g, {cell.rows(), cusp_stats.rows(), node_stats.rows(), items.rows(), seconds.rows()});
}

}  // namespace thom
