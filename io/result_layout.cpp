#include "io/result_layout.hpp"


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

Undecided reason_at(const std::string& path, std::int8_t r) {
  if (r < 0 || r > static_cast<int>(Undecided::RootMotion)) throw h5::LayoutError("'" + path + "' holds an unknown reason " + std::to_string(r));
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

// ---- ball roots

void BallRootColumns::add(const BallRoot& b, std::int32_t in_cell) {
  put<4>(unique, b.unique);
  put<4>(tight, b.tight);
  put_value(cell, in_cell);
}
BallRoot BallRootColumns::at(std::size_t i) const { return {box_at<4>(unique.row(i)), box_at<4>(tight.row(i))}; }

// ---- undecided boxes

template <int N>
void UndecidedKind<N>::add(const UndecidedBox<N>& u, std::int32_t in_cell) {
  put<N>(box, u.box);
  put_value(reason, static_cast<int>(u.why));
  put_value(cell, in_cell);
}
template <int N>
UndecidedBox<N> UndecidedKind<N>::at(std::size_t i) const {
  return {box_at<N>(box.row(i)), reason_at(std::string(name) + "_reason", reason.values[i])};
}
template struct UndecidedKind<2>;
template struct UndecidedKind<4>;

// ---- internal motion

void InternalMotionColumns::add(const Interval& theta2, const Interval& band, const Interval& line_theta3,
                                bool band_set_aside, bool line_proved, std::int32_t in_cell) {
  put(joint, theta2);
  put(joint, band);
  put(line, line_theta3);
  put_value(set_aside, band_set_aside ? 1 : 0);
  put_value(proved, line_proved ? 1 : 0);
  put_value(cell, in_cell);
}
Interval InternalMotionColumns::band_at(std::size_t i) const { return interval_at(joint.row(i) + 2); }
Interval InternalMotionColumns::line_at(std::size_t i) const { return interval_at(line.row(i)); }

// ---- singular set

void SingularSetColumns::add(const Box<2>& joint_box, const Box<2>& image, std::int32_t in_cell) {
  put<2>(joint, joint_box);
  put<2>(workspace, image);
  put_value(cell, in_cell);
}
Box<2> SingularSetColumns::joint_at(std::size_t i) const { return box_at<2>(joint.row(i)); }

// ---- cells

void CellColumns::add(const CellState& c) {
  for (int p = 0; p < kParamCount; ++p) put(params, c.params[p]);
  put_value(seconds, c.seconds);
  put_value(search_seconds, c.report.cusp_seconds);
  put_value(search_seconds, c.report.node_seconds);
  put_value(parent, c.parent);
  put_value(depth, c.depth);
  put_value(ball_roots_at_cusps, c.report.ball_roots_at_cusps);
  put_value(cusps_without_ball_root, c.report.cusps_without_ball_root);
  put_value(status, static_cast<int>(c.status));
  put_value(complete, c.complete ? 1 : 0);
  put_value(retried, c.retried ? 1 : 0);
  auto code = [&](bool searched_, bool at_centre) -> std::int8_t {
    if (!searched_) return c.report.straddling ? 4 : 0;
    return c.report.given_up ? 3 : at_centre ? 2 : 1;
  };
  put_value(searched, code(c.report.cusps_searched, c.report.cusps_at_centre));
  put_value(searched, code(c.report.nodes_searched, c.report.nodes_at_centre));
  put_value(role, static_cast<int>(c.role));
  put_value(verifies, c.verifies);
  put_value(sample, c.sample);
  put(cusp_stats, c.report.cusp_stats);
  put(node_stats, c.report.node_stats);
}
CellState CellColumns::at(std::size_t i) const {
  CellState c;
  for (int p = 0; p < kParamCount; ++p) c.params[p] = interval_at(params.row(i) + 2 * p);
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
  c.retried = retried.values[i] != 0;
  for (const int k : {0, 1})
    if (searched.row(i)[k] < 0 || searched.row(i)[k] > 4)
      throw h5::LayoutError("'/cells/searched' holds an unknown code " + std::to_string(searched.row(i)[k]));
  c.report.cusps_searched = searched.row(i)[0] != 0 && searched.row(i)[0] != 4;
  c.report.cusps_at_centre = searched.row(i)[0] == 2;
  c.report.nodes_searched = searched.row(i)[1] != 0 && searched.row(i)[1] != 4;
  c.report.nodes_at_centre = searched.row(i)[1] == 2;
  c.report.given_up = searched.row(i)[0] == 3 || searched.row(i)[1] == 3;
  c.report.straddling = searched.row(i)[0] == 4 || searched.row(i)[1] == 4;
  const int r = role.values[i];
  if (r < 0 || r > 2) throw h5::LayoutError("'/cells/role' holds an unknown role " + std::to_string(r));
  c.role = static_cast<CellRole>(r);
  c.verifies = verifies.values[i];
  c.sample = sample.values[i];
  c.report.cusp_stats = stats_at(cusp_stats.row(i));
  c.report.node_stats = stats_at(node_stats.row(i));
  return c;
}

// ---- sweep summary

SweepColumns::SweepColumns(std::vector<int> swept_parameters)
    : params({static_cast<hsize_t>(swept_parameters.size()), 2}), swept(std::move(swept_parameters)) {}

std::string SweepColumns::names() const {
  std::string out;
  for (const int p : swept) out += (out.empty() ? "" : ",") + std::string(Parameters::kNames[p]);
  return out;
}

void SweepColumns::add(const CellState& c) {
  for (const int p : swept) put(params, c.params[p]);
  for (int p = 0; p < kParamCount; ++p) put(full_params, c.params[p]);
  put_value(seconds, c.seconds);
  // Counts exist only for resolved cells and searches that ran; -1 otherwise.
  const bool counted = c.complete && !c.report.given_up;
  put_value(cusps, counted && c.report.cusps_searched ? static_cast<std::int32_t>(c.report.cusps.size()) : -1);
  put_value(nodes, counted && c.report.nodes_searched ? static_cast<std::int32_t>(c.report.nodes.size()) : -1);
  put_value(parent, c.parent);
  put_value(depth, c.depth);
  put_value(internal_motion, c.internal_motion.lines.empty() ? 0 : c.internal_motion.everywhere() ? 1 : 2);
  put_value(cusp_proof, c.report.cusps_at_centre ? 1 : 0);
  put_value(retried, c.retried ? 1 : 0);
  put_value(status, static_cast<int>(c.status));
}

// ---- verification designs

void VerifyColumns::add(const VerifyRecord& v) {
  for (int p = 0; p < kParamCount; ++p) put(params, v.design[p]);
  put_value(seconds, v.seconds);
  put_value(cell, v.cell);
  put_value(sample, v.sample);
  put_value(cusps, v.cusps);
  put_value(nodes, v.nodes);
  put_value(verdict, static_cast<int>(v.verdict));
  put_value(internal_motion, v.internal_motion);
}
VerifyRecord VerifyColumns::at(std::size_t i, CellRole role) const {
  VerifyRecord v;
  v.role = role;
  v.internal_motion = internal_motion.values[i] != 0 ? 1 : 0;
  for (int p = 0; p < kParamCount; ++p) v.design[p] = interval_at(params.row(i) + 2 * p);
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

void BoundaryColumns::add(const BoundaryRecord& b) {
  put_value(cell, b.cell);
  put_value(first, b.first);
  put_value(second, b.second);
  put_value(proved, b.proved);
  put_value(drawn, b.drawn);
  put_value(verdict, static_cast<int>(b.verdict));
}

// ---- balance

void write_balance(hid_t f, const std::string& g, const Balance& b) {
  BalanceColumns t;
  for (const RankBalance& r : b.ranks) {
    put_value(t.boxes, r.boxes);
    put_value(t.items, r.items);
    put_value(t.busy_seconds, r.busy_seconds);
    put_value(t.idle_seconds, r.idle_seconds);
  }
  t.write(f, g);
  h5::write_attribute(f, g, "requests", b.requests);
  h5::write_attribute(f, g, "donations", b.donations);
  h5::write_attribute(f, g, "donated_boxes", b.donated_boxes);
}
Balance read_balance(hid_t f, const std::string& g) {
  BalanceColumns t;
  t.read(f, g);
  Balance b;
  for (std::size_t i = 0; i < t.size(); ++i)
    b.ranks.push_back({t.boxes.values[i], t.items.values[i], t.busy_seconds.values[i], t.idle_seconds.values[i]});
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
    if (r[1] > 0xffffffffu || r[2] > static_cast<std::uint64_t>(kLastSearchKind) || r[3] > boxes.rows() - next_box)
      throw h5::LayoutError("'/checkpoint/items' row " + std::to_string(i) + " is inconsistent");
    WorkItem w;
    w.id = r[0];
    w.cell = static_cast<std::int32_t>(static_cast<std::uint32_t>(r[1]));
    w.kind = static_cast<SearchKind>(r[2]);
    for (std::uint64_t k = 0; k < r[3]; ++k, ++next_box) {
      FlatBox b;
      std::copy(boxes.row(next_box), boxes.row(next_box) + 2 * kFlatDims, b.begin());
      w.boxes.push_back(b);
    }
    out.push_back(std::move(w));
  }
  if (next_box != boxes.rows())
    throw h5::LayoutError("'/checkpoint/boxes' holds boxes that belong to no item");
  return out;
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

}  // namespace thom
