#include "io/collision_layout.hpp"

#include <limits>
#include <tuple>

#include "arith/constants.hpp"
#include "io/job_config.hpp"

namespace thom {
namespace {

using h5::Table;

void put(Table<double>& t, const Interval& x) {
  t.values.push_back(lo(x));
  t.values.push_back(hi(x));
}
template <class T, class V>
void put_value(Table<T>& t, V v) {
  t.values.push_back(static_cast<T>(v));
}
Interval interval_at(const double* p) { return Interval(p[0], p[1], true); }

void same_rows(const std::string& group, std::initializer_list<std::size_t> rows) {
  for (const std::size_t r : rows)
    if (r != *rows.begin()) throw h5::LayoutError("the datasets of '" + group + "' have different lengths");
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ",") + n;
  return s;
}
std::vector<std::string> split(const std::string& s) {
  std::vector<std::string> out;
  std::size_t start = 0;
  while (!s.empty()) {
    const std::size_t c = s.find(',', start);
    out.push_back(s.substr(start, c - start));
    if (c == std::string::npos) break;
    start = c + 1;
  }
  return out;
}

// The boxes of one paving class: θ1 of a 2-D paving is written as the whole turn.
struct BoxColumns {
  Table<double> box{{3, 2}};
  Table<std::int8_t> det_sign;
  Table<std::uint64_t> pairs{{2}};
  Table<std::int32_t> component, cell;
  Table<std::int8_t> kind;  // checkpoint only

  void add(const PavingBox& b, int dimension, std::int32_t in_cell, std::int32_t comp) {
    if (dimension == 2) put(box, Interval(-hi(pi_interval()), hi(pi_interval()), true));
    else put(box, b.box(0));
    put(box, b.box(1));
    put(box, b.box(2));
    put_value(det_sign, b.det_sign);
    pairs.values.push_back(b.pairs[0]);
    pairs.values.push_back(b.pairs[1]);
    put_value(component, comp);
    put_value(cell, in_cell);
    put_value(kind, static_cast<int>(b.kind));
  }
  PavingBox at(std::size_t i, int dimension, PavingClass k) const {
    PavingBox b;
    const double* r = box.row(i);
    b.box = Box<3>(dimension == 2 ? Interval(0.0) : interval_at(r), interval_at(r + 2), interval_at(r + 4));
    b.det_sign = det_sign.values[i];
    b.pairs = {pairs.row(i)[0], pairs.row(i)[1]};
    b.kind = k;
    return b;
  }
  void write(hid_t f, const std::string& g, bool with_pairs, bool with_component, bool with_kind) const {
    h5::write_table(f, g + "/box", box);
    h5::write_attribute(f, g + "/box", "coordinates", "theta1,theta2,theta3");
    h5::write_table(f, g + "/det_sign", det_sign);
    h5::write_attribute(f, g + "/det_sign", "meaning", "+1 / -1: det Df has this sign on the whole box, 0: it may vanish");
    if (with_pairs) {
      h5::write_table(f, g + "/pairs", pairs);
      h5::write_attribute(f, g + "/pairs", "meaning", "bit p of word p/64: pair p (row of /collision/pairs)");
    }
    if (with_component) h5::write_table(f, g + "/component", component);
    if (with_kind) {
      h5::write_table(f, g + "/kind", kind);
      h5::write_attribute(f, g + "/kind", "meaning", kPavingMeaning);
    }
    h5::write_table(f, g + "/cell", cell);
  }
  void read(hid_t f, const std::string& g, bool with_pairs, bool with_component, bool with_kind) {
    box = h5::read_table<double>(f, g + "/box", {3, 2});
    det_sign = h5::read_table<std::int8_t>(f, g + "/det_sign", {});
    if (with_pairs) pairs = h5::read_table<std::uint64_t>(f, g + "/pairs", {2});
    else pairs.values.assign(2 * box.rows(), 0);
    if (with_component) component = h5::read_table<std::int32_t>(f, g + "/component", {});
    else component.values.assign(box.rows(), -1);
    if (with_kind) kind = h5::read_table<std::int8_t>(f, g + "/kind", {});
    else kind.values.assign(box.rows(), 0);
    cell = h5::read_table<std::int32_t>(f, g + "/cell", {});
    same_rows(g, {box.rows(), det_sign.rows(), pairs.rows(), component.rows(), kind.rows(), cell.rows()});
  }
};

const char* verdict_name(PostureVerdict v) {
  switch (v) {
    case PostureVerdict::Yes: return "yes";
    case PostureVerdict::No: return "no";
    case PostureVerdict::Undecided: return "undecided";
    case PostureVerdict::NotAnalysed: break;
  }
  return "not analysed";
}
PostureVerdict verdict_of(const std::string& s) {
  if (s == "yes") return PostureVerdict::Yes;
  if (s == "no") return PostureVerdict::No;
  if (s == "undecided") return PostureVerdict::Undecided;
  if (s == "not analysed") return PostureVerdict::NotAnalysed;
  throw h5::LayoutError("'/posture_change' holds an unknown verdict");
}

void put_box3(Table<double>& t, const Box<3>& b, int dimension) {
  if (dimension == 2) put(t, Interval(-hi(pi_interval()), hi(pi_interval()), true));
  else put(t, b(0));
  put(t, b(1));
  put(t, b(2));
}
Box<3> box3_at(const double* r, int dimension) {
  return Box<3>(dimension == 2 ? Interval(0.0) : interval_at(r), interval_at(r + 2), interval_at(r + 4));
}

// The single cell with a collision analysis (collision jobs have one cell), or null.
const CellState* analysed_cell(const RunRecord& run, std::int32_t& index) {
  for (std::size_t i = 0; i < run.cells.size(); ++i)
    if (run.cells[i].complete && run.cells[i].collision.analysed) {
      index = static_cast<std::int32_t>(i);
      return &run.cells[i];
    }
  return nullptr;
}

}  // namespace

void write_collision(hid_t f, const RunRecord& run) {
  std::int32_t cell = 0;
  const CellState* c = analysed_cell(run, cell);
  const CollisionReport empty;
  const CollisionReport& r = c ? c->collision : empty;
  std::shared_ptr<const CollisionSpec> spec;
  try {
    spec = parse_config(run.config_path, run.config_text).search.collision;
  } catch (const std::exception&) {
  }
  h5::create_group(f, "/collision");
  h5::write_attribute(f, "/collision", "analysed", static_cast<std::int8_t>(r.analysed));
  h5::write_attribute(f, "/collision", "dimension", static_cast<std::int32_t>(r.analysed ? r.dimension : 0));
  h5::write_attribute(f, "/collision", "precision", spec ? spec->precision : std::numeric_limits<double>::quiet_NaN());
  h5::write_attribute(f, "/collision", "method",
                      !spec ? "" : spec->method == PairMethod::Plane ? "plane" : "subsegments");
  h5::write_attribute(f, "/collision", "boxes", r.stats.boxes);
  h5::write_attribute(f, "/collision", "bisections", r.stats.bisections);
  h5::write_attribute(f, "/collision", "seconds", r.seconds);
  h5::write_attribute(f, "/collision", "analysis_seconds", r.analysis_seconds);

  // The capsules and pairs.
  Table<double> segment{{2, 3, 2}}, radius{{2}};
  Table<std::int8_t> body, obstacle;
  Table<std::int32_t> pairs{{2}};
  std::vector<std::string> names, pair_names;
  if (spec && r.analysed) {
    for (const CapsuleSpec& s : spec->solids) {
      for (const Vec3I* p : {&s.a, &s.b})
        for (const Interval& x : *p) put(segment, x);
      put(radius, s.radius);
      put_value(body, static_cast<int>(s.body));
      put_value(obstacle, s.obstacle ? 1 : 0);
      names.push_back(s.name);
    }
    for (std::size_t p = 0; p < spec->pairs.size(); ++p) {
      put_value(pairs, spec->pairs[p][0]);
      put_value(pairs, spec->pairs[p][1]);
      pair_names.push_back(spec->pair_name(static_cast<int>(p)));
    }
  }
  h5::write_table(f, "/collision/solids/segment", segment);
  h5::write_attribute(f, "/collision/solids/segment", "frame", "the body's frame (obstacles: the world)");
  h5::write_table(f, "/collision/solids/radius", radius);
  h5::write_table(f, "/collision/solids/body", body);
  h5::write_attribute(f, "/collision/solids/body", "meaning", "0 base, 1 link1, 2 link2, 3 link3");
  h5::write_attribute(f, "/collision/solids/body", "names", joined(names));
  h5::write_table(f, "/collision/solids/obstacle", obstacle);
  h5::write_table(f, "/collision/pairs", pairs);
  h5::write_attribute(f, "/collision/pairs", "names", joined(pair_names));

  BoxColumns free, colliding, undecided;
  for (std::size_t i = 0; i < r.free.size(); ++i) free.add(r.free[i], r.dimension, cell, r.free_component[i]);
  for (const PavingBox& b : r.colliding) colliding.add(b, r.dimension, cell, -1);
  for (const PavingBox& b : r.undecided) undecided.add(b, r.dimension, cell, -1);
  free.write(f, "/collision/free", false, true, false);
  colliding.write(f, "/collision/colliding", true, false, false);
  undecided.write(f, "/collision/undecided", true, false, false);

  Table<std::int8_t> comp_sign;
  Table<std::uint64_t> comp_boxes;
  Table<double> comp_measure;
  Table<std::int32_t> comp_cell;
  for (const ComponentInfo& k : r.components) {
    put_value(comp_sign, k.det_sign);
    put_value(comp_boxes, k.boxes);
    put_value(comp_measure, k.measure);
    put_value(comp_cell, cell);
  }
  h5::write_table(f, "/collision/components/det_sign", comp_sign);
  h5::write_table(f, "/collision/components/boxes", comp_boxes);
  h5::write_table(f, "/collision/components/measure", comp_measure);
  h5::write_table(f, "/collision/components/cell", comp_cell);

  // Accessibility.
  Table<std::int8_t> cusp_verdict, node_verdict{{2}};
  Table<double> cusp_t1{{2}}, node_t1{{2}};
  Table<std::int32_t> cusp_t1_of, node_t1_of{{2}};
  for (std::size_t i = 0; i < r.cusps.size(); ++i) {
    put_value(cusp_verdict, static_cast<int>(r.cusps[i].verdict));
    for (const Interval& t : r.cusps[i].free_theta1) put(cusp_t1, t), put_value(cusp_t1_of, i);
  }
  for (std::size_t i = 0; i < r.nodes.size(); ++i)
    for (int k = 0; k < 2; ++k) {
      put_value(node_verdict, static_cast<int>(r.nodes[i][k].verdict));
      for (const Interval& t : r.nodes[i][k].free_theta1) put(node_t1, t), put_value(node_t1_of, i), put_value(node_t1_of, k);
    }
  h5::write_table(f, "/accessibility/cusps/verdict", cusp_verdict);
  h5::write_attribute(f, "/accessibility/cusps/verdict", "meaning", kAccessMeaning);
  h5::write_table(f, "/accessibility/cusps/free_theta1", cusp_t1);
  h5::write_table(f, "/accessibility/cusps/free_theta1_of", cusp_t1_of);
  h5::write_table(f, "/accessibility/nodes/verdict", node_verdict);
  h5::write_attribute(f, "/accessibility/nodes/verdict", "meaning", kAccessMeaning);
  h5::write_table(f, "/accessibility/nodes/free_theta1", node_t1);
  h5::write_table(f, "/accessibility/nodes/free_theta1_of", node_t1_of);

  // Paths.
  Table<double> waypoints{{3, 2}}, first{{2}}, crossings{{2}}, vanish{{2}};
  Table<std::int32_t> waypoint_of, crossing_of, vanish_of;
  Table<std::int8_t> collision, singular, det_sign;
  std::vector<std::string> path_names;
  for (std::size_t i = 0; i < r.paths.size(); ++i) {
    const PathReport& p = r.paths[i];
    path_names.push_back(p.name);
    if (spec && i < spec->paths.size())
      for (const Vec3I& w : spec->paths[i].waypoints) {
        for (const Interval& x : w) put(waypoints, x);
        put_value(waypoint_of, i);
      }
    put_value(collision, p.collision);
    put(first, p.first_collision);
    put_value(singular, p.singular);
    put_value(det_sign, p.det_sign);
    for (const Interval& x : p.crossings) put(crossings, x), put_value(crossing_of, i);
    for (const Interval& x : p.may_vanish) put(vanish, x), put_value(vanish_of, i);
  }
  h5::write_table(f, "/paths/waypoints", waypoints);
  h5::write_table(f, "/paths/waypoint_of", waypoint_of);
  h5::write_table(f, "/paths/collision", collision);
  h5::write_attribute(f, "/paths/collision", "meaning", "0 collision-free (proved), 1 colliding (proved), 2 undecided");
  h5::write_attribute(f, "/paths/collision", "names", joined(path_names));
  h5::write_table(f, "/paths/first_collision", first);
  h5::write_table(f, "/paths/singular", singular);
  h5::write_attribute(f, "/paths/singular", "meaning",
                      "0 singularity-free (det sign proved constant), 1 crosses the singular set (proved), 2 undecided");
  h5::write_table(f, "/paths/det_sign", det_sign);
  h5::write_table(f, "/paths/crossings", crossings);
  h5::write_table(f, "/paths/crossing_of", crossing_of);
  h5::write_table(f, "/paths/may_vanish", vanish);
  h5::write_table(f, "/paths/may_vanish_of", vanish_of);

  // Posture change.
  const PostureReport& pc = r.posture;
  Table<double> points{{3, 2}}, workspace{{2, 2}}, tip{{3, 2}}, chain{{3, 2}};
  if (pc.verdict == PostureVerdict::Yes) {
    put_box3(points, pc.first, r.dimension);
    put_box3(points, pc.second, r.dimension);
    put(workspace, pc.workspace(0));
    put(workspace, pc.workspace(1));
    for (const Interval& x : pc.tip) put(tip, x);
    for (const Box<3>& b : pc.chain) put_box3(chain, b, r.dimension);
  }
  h5::create_group(f, "/posture_change");
  h5::write_attribute(f, "/posture_change", "verdict", verdict_name(pc.verdict));
  h5::write_attribute(f, "/posture_change", "reason", pc.reason);
  h5::write_attribute(f, "/posture_change", "component", pc.component);
  h5::write_attribute(f, "/posture_change", "det_sign", pc.det_sign);
  h5::write_attribute(f, "/posture_change", "candidates", pc.candidates);
  h5::write_table(f, "/posture_change/points", points);
  h5::write_table(f, "/posture_change/workspace", workspace);
  h5::write_table(f, "/posture_change/tip", tip);
  h5::write_table(f, "/posture_change/chain", chain);
}

void write_collision_checkpoint(hid_t f, const RunRecord& run) {
  BoxColumns boxes;
  Table<std::int32_t> cell;
  Table<std::uint64_t> stats{{6}}, items;
  Table<double> seconds;
  for (std::size_t i = 0; i < run.cells.size(); ++i) {
    const CellState& c = run.cells[i];
    if (c.complete) continue;
    const CollisionCollector& k = c.collision_collected;
    if (k.items == 0 && k.boxes.empty()) continue;
    put_value(cell, i);
    for (const std::uint64_t v : {k.stats.boxes, k.stats.newton_calls, k.stats.bisections, k.stats.excluded,
                                  k.stats.solutions, k.stats.indeterminate})
      stats.values.push_back(v);
    put_value(items, k.items);
    put_value(seconds, k.seconds);
    for (const PavingBox& b : k.boxes) {
      // Raw: θ1 as the paving holds it.
      boxes.add(b, 3, static_cast<std::int32_t>(i), -1);
    }
  }
  boxes.write(f, "/checkpoint/raw/collision", true, false, true);
  h5::write_table(f, "/checkpoint/raw/collision/cells", cell);
  h5::write_table(f, "/checkpoint/raw/collision/stats", stats);
  h5::write_table(f, "/checkpoint/raw/collision/items", items);
  h5::write_table(f, "/checkpoint/raw/collision/seconds", seconds);
}

void read_collision(hid_t f, RunRecord& run) {
  if (!h5::exists(f, "/collision")) return;
  auto cell_at = [&](std::int32_t i, const std::string& table) -> CellState& {
    if (i < 0 || static_cast<std::size_t>(i) >= run.cells.size())
      throw h5::LayoutError("'" + table + "' refers to cell " + std::to_string(i) + ", which does not exist");
    return run.cells[i];
  };
  // The raw paving of unfinished cells.
  if (h5::exists(f, "/checkpoint/raw/collision")) {
    BoxColumns raw;
    raw.read(f, "/checkpoint/raw/collision", true, false, true);
    const auto cells = h5::read_table<std::int32_t>(f, "/checkpoint/raw/collision/cells", {});
    const auto stats = h5::read_table<std::uint64_t>(f, "/checkpoint/raw/collision/stats", {6});
    const auto items = h5::read_table<std::uint64_t>(f, "/checkpoint/raw/collision/items", {});
    const auto seconds = h5::read_table<double>(f, "/checkpoint/raw/collision/seconds", {});
    same_rows("/checkpoint/raw/collision", {cells.rows(), stats.rows(), items.rows(), seconds.rows()});
    for (std::size_t i = 0; i < cells.rows(); ++i) {
      CollisionCollector& k = cell_at(cells.values[i], "/checkpoint/raw/collision/cells").collision_collected;
      const std::uint64_t* s = stats.row(i);
      k.stats.boxes = s[0], k.stats.newton_calls = s[1], k.stats.bisections = s[2];
      k.stats.excluded = s[3], k.stats.solutions = s[4], k.stats.indeterminate = s[5];
      k.items = items.values[i];
      k.seconds = seconds.values[i];
    }
    for (std::size_t i = 0; i < raw.box.rows(); ++i) {
      const int kind = raw.kind.values[i];
      if (kind < 0 || kind > 2) throw h5::LayoutError("'/checkpoint/raw/collision/kind' holds an unknown class");
      CellState& c = cell_at(raw.cell.values[i], "/checkpoint/raw/collision/cell");
      if (c.complete) throw h5::LayoutError("'/checkpoint/raw/collision' holds boxes of a complete cell");
      c.collision_collected.boxes.push_back(raw.at(i, 3, static_cast<PavingClass>(kind)));
    }
  }
  if (h5::read_attribute<std::int8_t>(f, "/collision", "analysed") == 0) return;
  const int dimension = h5::read_attribute<std::int32_t>(f, "/collision", "dimension");
  if (dimension != 2 && dimension != 3) throw h5::LayoutError("'/collision' has dimension " + std::to_string(dimension));
  BoxColumns free, colliding, undecided;
  free.read(f, "/collision/free", false, true, false);
  colliding.read(f, "/collision/colliding", true, false, false);
  undecided.read(f, "/collision/undecided", true, false, false);
  const BoxColumns* all[] = {&free, &colliding, &undecided};
  std::int32_t cell = -1;
  for (const BoxColumns* b : all)
    for (const std::int32_t c : b->cell.values) {
      if (cell >= 0 && c != cell) throw h5::LayoutError("'/collision' holds boxes of several cells");
      cell = c;
    }
  if (cell < 0) cell = 0;
  CellState& c = cell_at(cell, "/collision/free/cell");
  CollisionReport& r = c.collision;
  r.analysed = true;
  r.dimension = dimension;
  r.stats.boxes = h5::read_attribute<std::uint64_t>(f, "/collision", "boxes");
  r.stats.bisections = h5::read_attribute<std::uint64_t>(f, "/collision", "bisections");
  r.seconds = h5::read_attribute<double>(f, "/collision", "seconds");
  r.analysis_seconds = h5::read_attribute<double>(f, "/collision", "analysis_seconds");
  for (std::size_t i = 0; i < free.box.rows(); ++i) {
    r.free.push_back(free.at(i, dimension, PavingClass::Free));
    r.free_component.push_back(free.component.values[i]);
  }
  for (std::size_t i = 0; i < colliding.box.rows(); ++i) r.colliding.push_back(colliding.at(i, dimension, PavingClass::Colliding));
  for (std::size_t i = 0; i < undecided.box.rows(); ++i) r.undecided.push_back(undecided.at(i, dimension, PavingClass::Undecided));
  r.stats.excluded = r.free.size(), r.stats.solutions = r.colliding.size(), r.stats.indeterminate = r.undecided.size();

  const auto comp_sign = h5::read_table<std::int8_t>(f, "/collision/components/det_sign", {});
  const auto comp_boxes = h5::read_table<std::uint64_t>(f, "/collision/components/boxes", {});
  const auto comp_measure = h5::read_table<double>(f, "/collision/components/measure", {});
  same_rows("/collision/components", {comp_sign.rows(), comp_boxes.rows(), comp_measure.rows()});
  for (std::size_t i = 0; i < comp_sign.rows(); ++i)
    r.components.push_back({comp_sign.values[i], comp_boxes.values[i], comp_measure.values[i]});

  auto access = [](std::int8_t v) {
    if (v < 0 || v > 3) throw h5::LayoutError("'/accessibility' holds an unknown verdict");
    return static_cast<Access>(v);
  };
  const auto cv = h5::read_table<std::int8_t>(f, "/accessibility/cusps/verdict", {});
  const auto ct = h5::read_table<double>(f, "/accessibility/cusps/free_theta1", {2});
  const auto co = h5::read_table<std::int32_t>(f, "/accessibility/cusps/free_theta1_of", {});
  for (const std::int8_t v : cv.values) r.cusps.push_back({access(v), {}});
  for (std::size_t i = 0; i < ct.rows(); ++i) {
    if (co.values[i] < 0 || static_cast<std::size_t>(co.values[i]) >= r.cusps.size())
      throw h5::LayoutError("'/accessibility/cusps/free_theta1_of' refers to no cusp");
    r.cusps[co.values[i]].free_theta1.push_back(interval_at(ct.row(i)));
  }
  const auto nv = h5::read_table<std::int8_t>(f, "/accessibility/nodes/verdict", {2});
  const auto nt = h5::read_table<double>(f, "/accessibility/nodes/free_theta1", {2});
  const auto no = h5::read_table<std::int32_t>(f, "/accessibility/nodes/free_theta1_of", {2});
  for (std::size_t i = 0; i < nv.rows(); ++i)
    r.nodes.push_back({Accessibility{access(nv.row(i)[0]), {}}, Accessibility{access(nv.row(i)[1]), {}}});
  for (std::size_t i = 0; i < nt.rows(); ++i) {
    const std::int32_t n = no.row(i)[0], k = no.row(i)[1];
    if (n < 0 || static_cast<std::size_t>(n) >= r.nodes.size() || k < 0 || k > 1)
      throw h5::LayoutError("'/accessibility/nodes/free_theta1_of' refers to no node point");
    r.nodes[n][k].free_theta1.push_back(interval_at(nt.row(i)));
  }

  const auto pcol = h5::read_table<std::int8_t>(f, "/paths/collision", {});
  const auto pfirst = h5::read_table<double>(f, "/paths/first_collision", {2});
  const auto psing = h5::read_table<std::int8_t>(f, "/paths/singular", {});
  const auto psign = h5::read_table<std::int8_t>(f, "/paths/det_sign", {});
  same_rows("/paths", {pcol.rows(), pfirst.rows(), psing.rows(), psign.rows()});
  const std::vector<std::string> names = split(h5::read_string_attribute(f, "/paths/collision", "names"));
  for (std::size_t i = 0; i < pcol.rows(); ++i) {
    PathReport p;
    p.name = i < names.size() ? names[i] : "";
    p.collision = pcol.values[i];
    p.first_collision = interval_at(pfirst.row(i));
    p.singular = psing.values[i];
    p.det_sign = psign.values[i];
    r.paths.push_back(p);
  }
  for (const auto& [data, of, member] :
       {std::tuple{"/paths/crossings", "/paths/crossing_of", &PathReport::crossings},
        std::tuple{"/paths/may_vanish", "/paths/may_vanish_of", &PathReport::may_vanish}}) {
    const auto x = h5::read_table<double>(f, data, {2});
    const auto o = h5::read_table<std::int32_t>(f, of, {});
    same_rows(data, {x.rows(), o.rows()});
    for (std::size_t i = 0; i < x.rows(); ++i) {
      if (o.values[i] < 0 || static_cast<std::size_t>(o.values[i]) >= r.paths.size())
        throw h5::LayoutError(std::string("'") + of + "' refers to no path");
      (r.paths[o.values[i]].*member).push_back(interval_at(x.row(i)));
    }
  }

  PostureReport& pc = r.posture;
  pc.verdict = verdict_of(h5::read_string_attribute(f, "/posture_change", "verdict"));
  pc.reason = h5::read_string_attribute(f, "/posture_change", "reason");
  pc.component = h5::read_attribute<std::int32_t>(f, "/posture_change", "component");
  pc.det_sign = h5::read_attribute<std::int8_t>(f, "/posture_change", "det_sign");
  pc.candidates = h5::read_attribute<std::uint64_t>(f, "/posture_change", "candidates");
  const auto points = h5::read_table<double>(f, "/posture_change/points", {3, 2});
  const auto workspace = h5::read_table<double>(f, "/posture_change/workspace", {2, 2});
  const auto tip = h5::read_table<double>(f, "/posture_change/tip", {3, 2});
  const auto chain = h5::read_table<double>(f, "/posture_change/chain", {3, 2});
  if (pc.verdict == PostureVerdict::Yes) {
    if (points.rows() != 2 || workspace.rows() != 1 || tip.rows() != 1)
      throw h5::LayoutError("'/posture_change' says yes without its certificate");
    pc.first = box3_at(points.row(0), dimension);
    pc.second = box3_at(points.row(1), dimension);
    pc.workspace = Box<2>(interval_at(workspace.row(0)), interval_at(workspace.row(0) + 2));
    pc.tip = {interval_at(tip.row(0)), interval_at(tip.row(0) + 2), interval_at(tip.row(0) + 4)};
    for (std::size_t i = 0; i < chain.rows(); ++i) pc.chain.push_back(box3_at(chain.row(i), dimension));
  }
}

}  // namespace thom
