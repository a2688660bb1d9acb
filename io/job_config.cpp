#include "io/job_config.hpp"

#include <sys/stat.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <cstdint>
#include <cstdio>
#include <map>
#include <cerrno>
#include <cstring>
#include <fstream>

#include "arith/constants.hpp"
#include "arith/decimal.hpp"
#include "io/collision_config.hpp"
#include "io/config_values.hpp"
#include "io/ini_reader.hpp"
#include "io/message_text.hpp"
#include "io/parameter_index.hpp"

namespace thom {
namespace {

constexpr std::array<const char*, 4> kSections = {"manipulator", "search", "output", "sweep"};
constexpr std::array<const char*, 12> kSearchKeys = {
    "theta2", "theta3", "cusp_precision", "node_precision", "floor", "band_width",
    "newton", "cusps", "nodes", "singular_set_precision", "item_budget", "mirror"};
constexpr std::array<const char*, 3> kOutputKeys = {"file", "flush_seconds", "checkpoint_seconds"};
constexpr int kRequired = 4;  // d2, d3, d4, r2 (the first four of Parameters::kNames)
constexpr int kMaxRefineDepth = 20;
constexpr int kMaxVerify = 1000;
constexpr double kMaxAngle = kTwoPi;  // 2π, rounded down
constexpr double kMaxLength = 1e6;
// Below this, boxes of angles near π (one ulp: 4.4e-16) cannot be cut in two.
constexpr double kMinFloor = 1e-15;

template <std::size_t N>
bool listed(const std::array<const char*, N>& names, const std::string& s) {
  for (const char* n : names)
    if (s == n) return true;
  return false;
}

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// The section a key belongs to, for "unknown key" hints; empty if none.
std::string home_of(const std::string& key) {
  if (parameter_index(key) >= 0) return "manipulator";
  if (listed(kSearchKeys, key)) return "search";
  if (listed(kOutputKeys, key)) return "output";
  if (key == "refine_depth" || key == "verify" || key == "witnesses" || key == "give_up" || key == "cell_budget" ||
      key == "leaf_precision" || key == "retry_precision" || key == "retry_budget")
    return "sweep";
  return "";
}

[[noreturn]] void unknown_key(const ConfigSite& at, const std::string& section) {
  std::string msg = "unknown key in [" + section + "]";
  const std::string home = home_of(at.key), home_lower = home_of(lower(at.key));
  if (!home.empty() && home != section) msg += " (it belongs in [" + home + "])";
  else if (home.empty() && !home_lower.empty()) msg += " (keys are lower case: '" + lower(at.key) + "')";
  at.fail(msg);
}

// The default joint box: the tightest hull of the decimals [-3.1415, 3.1415].
Interval default_joint_range() {
  return Interval(lo(*parse_decimal("-3.1415")), hi(*parse_decimal("3.1415")), true);
}

NewtonOperator read_newton(const ConfigSite& at, const std::string& v) {
  if (v == "hansen-sengupta") return NewtonOperator::HansenSengupta;
  if (v == "krawczyk") return NewtonOperator::Krawczyk;
  at.fail("expected 'hansen-sengupta' or 'krawczyk', got '" + excerpt(v) + "'");
}

double read_floor(const ConfigSite& at, const std::string& v) {
  const double f = read_positive(at, v);
  if (!(f >= kMinFloor))
    at.fail("must be at least 1e-15 (boxes of angles near pi cannot be cut in two below it), got '" + excerpt(v) + "'");
  return f;
}

void read_search(JobConfig& c, const ConfigSite& at, const std::string& v) {
  SearchSettings& s = c.search;
  const std::string& k = at.key;
  if (k == "theta2") s.theta2 = read_joint_range(at, v);
  else if (k == "theta3") s.theta3 = read_joint_range(at, v);
  else if (k == "cusp_precision") s.cusp_precision = read_positive(at, v);
  else if (k == "node_precision") s.node_precision = read_positive(at, v);
  else if (k == "floor") s.floor = read_floor(at, v);
  else if (k == "band_width") s.band_width = read_positive(at, v);
  else if (k == "newton") s.newton = read_newton(at, v);
  else if (k == "cusps") s.search_cusps = read_yes_no(at, v);
  else if (k == "nodes") s.search_nodes = read_yes_no(at, v);
  else if (k == "mirror") s.mirror = read_yes_no(at, v);
  else if (k == "singular_set_precision") c.singular_set_precision = read_positive(at, v);
  else if (k == "item_budget") c.item_budget = static_cast<std::uint64_t>(read_integer(at, v, 0));
  else unknown_key(at, "search");
}

void read_output(JobConfig& c, const ConfigSite& at, const std::string& v) {
  if (at.key == "file") c.output = v;
  else if (at.key == "flush_seconds") c.flush_seconds = read_positive(at, v);
  else if (at.key == "checkpoint_seconds") c.checkpoint_seconds = read_positive(at, v);
  else unknown_key(at, "output");
}

// What a parameter may be (io/FORMAT.md, "Parameters"), for every robot of its interval.
// d2, d3, d4 are distances between joint axes along their common normal: > 0. A
// negative one is the same mechanism written with the normal reversed (its equivalent
// with |d| is given), a zero one a robot whose singular set is not a curve.
void check_parameter(const ConfigSite& at, int p, const Interval& x, const std::string& v) {
  static const char* const kNegative[3] = {
      "d2 < 0 is the robot with |d2|, beta2 -> pi - beta2 and theta2 + pi",
      "d3 < 0 is the robot with |d3|, beta3 -> pi - beta3, theta2 + pi and theta3 + pi",
      "d4 < 0 is the robot with |d4| and theta3 + pi"};
  static const char* const kZero[3] = {
      "at d2 = 0 joint axes 1 and 2 intersect and whole circles theta3 = const are singular",
      "at d3 = 0 joint axes 2 and 3 intersect and the tip meets axis 2 on whole lines of joint space",
      "at d4 = 0 the tip lies on joint axis 3, which then does not move it (det Df = 0 everywhere)"};
  const std::string value = "'" + excerpt(v) + "'";
  if (p <= 2 && lo(x) < 0.0)
    at.fail("a length between joint axes must be > 0, got " + value + " (" + kNegative[p] + ": see io/FORMAT.md, Parameters)");
  if (p <= 2 && !(lo(x) > 0.0))
    at.fail("a length between joint axes must be > 0, got " + value + ": " + kZero[p] +
            ", cusps and nodes are not isolated there (io/FORMAT.md, Parameters)");
  if (p >= 5 && !(lo(x) >= -kMaxAngle && hi(x) <= kMaxAngle))
    at.fail("an angle in radians must lie in [-2*pi, 2*pi], got " + value);
  if (!(lo(x) >= -kMaxLength && hi(x) <= kMaxLength))
    at.fail("a length must lie in [-1e6, 1e6], got " + value + " (only ratios matter: scale the robot)");
}

void read_sweep(JobConfig& c, const ConfigSite& at, const std::string& v) {
  if (at.key == "refine_depth") {
    c.sweep.refine_depth = read_integer(at, v, 0);
    if (c.sweep.refine_depth > kMaxRefineDepth)
      at.fail("at most " + std::to_string(kMaxRefineDepth) + ", got " + excerpt(v) +
              " (each level may split every cell not proved into 2^P cells)");
    return;
  }
  if (at.key == "verify") {
    c.verify = read_integer(at, v, 0);
    if (c.verify > kMaxVerify)
      at.fail("at most " + std::to_string(kMaxVerify) + " designs per proved cell, got " + excerpt(v));
    return;
  }
  if (at.key == "give_up") {
    c.sweep.give_up = read_yes_no(at, v);
    return;
  }
  if (at.key == "cell_budget") {
    c.sweep.cell_budget = static_cast<std::uint64_t>(read_integer(at, v, 0));
    return;
  }
  if (at.key == "leaf_precision") {
    c.sweep.leaf_precision = read_positive(at, v);
    return;
  }
  if (at.key == "retry_precision") {
    c.sweep.retry_precision = read_positive(at, v);
    return;
  }
  if (at.key == "retry_budget") {
    c.sweep.retry_budget = static_cast<std::uint64_t>(read_integer(at, v, 0));
    return;
  }
  if (at.key == "witnesses") {
    c.witnesses = read_integer(at, v, 0);
    if (c.witnesses > kMaxVerify)
      at.fail("at most " + std::to_string(kMaxVerify) + " designs per boundary leaf, got " + excerpt(v));
    return;
  }
  const int p = parameter_index(at.key);
  if (p < 0) unknown_key(at, "sweep");
  const SweepRange r = read_sweep_range(at, v);
  check_parameter(at, p, r.range, v);
  c.sweep.axes.push_back({p, r.range, r.cells});
}

// [dh] gives the robot: not together with [manipulator], nor with a sweep of thom's
// parameters (their names would not be the table's).
void apply_dh(JobConfig& c, DhConfig dh, int manipulator_line, std::array<bool, kParamCount>& given) {
  if (manipulator_line > 0)
    throw ConfigError(c.path, std::max(manipulator_line, dh.line), manipulator_line > dh.line ? "[manipulator]" : "[dh]",
                      "[manipulator] and [dh] both give the robot: use one of them");
  if (!c.sweep.axes.empty())
    throw ConfigError(c.path, dh.line, "[dh]",
                      "a [sweep] of thom's parameters cannot be combined with [dh] (write the robot in [manipulator])");
  c.manipulator = dh.conversion.parameters;
  given.fill(true);
  c.dh = std::move(dh);
}

// Checks that need several keys: a precision no smaller than the joint box decides
// nothing, a grid must fit the file's 32-bit cell index.
void check_together(const JobConfig& c, const std::string& path, const std::map<std::string, int>& line_of) {
  auto line = [&](const std::string& key, const std::string& fallback) {
    const auto it = line_of.find(key);
    if (it != line_of.end()) return std::make_pair(it->second, key.substr(key.find('.') + 1));
    const auto jt = line_of.find(fallback);
    return std::make_pair(jt == line_of.end() ? 0 : jt->second, fallback.substr(fallback.find('.') + 1));
  };
  const double w2 = hi(c.search.theta2) - lo(c.search.theta2), w3 = hi(c.search.theta3) - lo(c.search.theta3);
  const double joint = std::min(w2, w3);
  const auto narrow = line_of.count("search.theta2") && w2 <= w3 ? "search.theta2" : "search.theta3";
  auto too_coarse = [&](const char* key, double precision, double limit, const char* what) {
    if (!(precision < limit)) {
      const auto [l, k] = line(key, narrow);
      char buf[160];
      std::snprintf(buf, sizeof buf, "%s %.6g is not smaller than %s (%.6g): nothing could be decided", key + 7,
                    precision, what, limit);
      throw ConfigError(path, l, k, buf);
    }
  };
  if (!c.search.search_cusps && !c.search.search_nodes && !c.search.collision) {
    const auto [l, k] = line_of.at("search.cusps") > line_of.at("search.nodes") ? line("search.cusps", "")
                                                                                 : line("search.nodes", "");
    throw ConfigError(path, l, k, "cusps = no, nodes = no and no collision analysis: there is nothing to search");
  }
  too_coarse("search.cusp_precision", c.search.cusp_precision, joint, "the joint box");
  too_coarse("search.node_precision", c.search.node_precision, joint, "the joint box");
  if (c.sweep.leaf_precision > c.search.cusp_precision) {
    const auto [l, k] = line("sweep.leaf_precision", "sweep.leaf_precision");
    char buf[160];
    std::snprintf(buf, sizeof buf, "%.6g is coarser than search.cusp_precision (%.6g): the last depth's cells are searched finer, not coarser",
                  c.sweep.leaf_precision, c.search.cusp_precision);
    throw ConfigError(path, l, k, buf);
  }
  // The second search must cut finer than the leaf's first, or it repeats it box for box.
  const bool leaf_set = c.sweep.leaf_precision > 0.0;
  const double first = leaf_set ? c.sweep.leaf_precision : c.search.cusp_precision;
  if (c.sweep.retry_precision >= first) {
    const auto [l, k] = line("sweep.retry_precision", "sweep.retry_precision");
    char buf[200];
    std::snprintf(buf, sizeof buf, "%.6g is not finer than %s (%.6g), the precision of the leaves' first search: the second would repeat it",
                  c.sweep.retry_precision, leaf_set ? "sweep.leaf_precision" : "search.cusp_precision", first);
    throw ConfigError(path, l, k, buf);
  }
  if (c.sweep.retry_precision > 0.0 && c.witnesses == 0) {
    const auto [l, k] = line("sweep.retry_precision", "sweep.retry_precision");
    throw ConfigError(path, l, k,
                      "a leaf is searched again when its witnesses do not certify it: retry_precision needs witnesses >= 1");
  }
  if (c.search.band_width > 0.0) too_coarse("search.band_width", c.search.band_width, w3, "the theta3 range");
  if (c.singular_set_precision > 0.0)
    too_coarse("search.singular_set_precision", c.singular_set_precision, kTwoPi, "the torus (2*pi)");
  if (c.sweep.active() && sweep_cell_count(c.sweep) > static_cast<std::uint64_t>(INT32_MAX)) {
    const std::string last = "sweep." + std::string(Parameters::kNames[c.sweep.axes.back().parameter]);
    const auto [l, k] = line(last, last);
    throw ConfigError(path, l, k,
                      "the sweep grid has " + std::to_string(sweep_cell_count(c.sweep)) +
                          " cells, more than 2147483647 (the result file numbers cells with 32 bits)");
  }
}

}  // namespace

JobConfig parse_config(const std::string& path, const std::string& text) {
  const IniDocument doc = read_ini(path, text);
  int manipulator_line = 0, dh_line = 0;
  std::vector<IniEntry> dh_entries;
  for (const IniSection& s : doc.sections) {
    if (!listed(kSections, s.name) && s.name != "dh" && !is_collision_section(s.name))
      throw ConfigError(path, s.line, "[" + s.name + "]",
                        "unknown section (expected [manipulator], [search], [output], [sweep] or [dh])");
    if (s.name == "manipulator") manipulator_line = s.line;
    if (s.name == "dh") dh_line = s.line;
  }

  JobConfig c;
  c.path = path;
  c.text = text;
  c.search.theta2 = c.search.theta3 = default_joint_range();
  std::array<bool, kParamCount> given{};
  std::map<std::string, int> line_of;  // "section.key" -> line
  for (const IniEntry& e : doc.entries) {
    const ConfigSite at{path, e.line, e.key};
    line_of[e.section + "." + e.key] = e.line;
    if (e.section == "manipulator") {
      const int p = parameter_index(e.key);
      if (p < 0) unknown_key(at, e.section);
      c.manipulator[p] = read_number_or_interval(at, e.value);
      check_parameter(at, p, c.manipulator[p], e.value);
      given[p] = true;
    } else if (e.section == "search") {
      read_search(c, at, e.value);
    } else if (e.section == "output") {
      read_output(c, at, e.value);
    } else if (e.section == "dh") {
      dh_entries.push_back(e);
    } else if (is_collision_section(e.section)) {
      continue;  // read_collision, once the manipulator is known
    } else {
      read_sweep(c, at, e.value);
    }
  }
  if (dh_line > 0) apply_dh(c, read_dh_section(path, dh_line, dh_entries), manipulator_line, given);
  // A swept parameter takes its range from [sweep], whatever [manipulator] says.
  for (const SweepAxis& a : c.sweep.axes) {
    c.manipulator[a.parameter] = a.range;
    given[a.parameter] = true;
  }
  for (int p = 0; p < kRequired; ++p)
    if (!given[p])
      throw ConfigError(path, manipulator_line, std::string(Parameters::kNames[p]),
                        "missing (required in [manipulator])");
  c.search.collision = read_collision(path, doc, c.manipulator);
  check_together(c, path, line_of);
  if (c.search.collision && c.sweep.active())
    for (const IniSection& s : doc.sections)
      if (s.name == "sweep")
        throw ConfigError(path, s.line, "[sweep]", "a collision analysis is for one manipulator, not a sweep");
  return c;
}

JobConfig load_config(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw ConfigError(path, 0, "", std::string("cannot read: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw ConfigError(path, 0, "", "cannot read: is a directory");
  // A FIFO would block, a device (/dev/zero) never end: only regular files, read with a bound.
  if (!S_ISREG(st.st_mode)) throw ConfigError(path, 0, "", "cannot read: not a regular file (a FIFO or a device?)");
  constexpr std::size_t kMaxBytes = std::size_t{1} << 20;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, 0, "", std::string("cannot read: ") + std::strerror(errno));
  std::string text(kMaxBytes + 1, '\0');
  in.read(text.data(), static_cast<std::streamsize>(text.size()));
  if (in.bad()) throw ConfigError(path, 0, "", "cannot read: read error");
  text.resize(static_cast<std::size_t>(in.gcount()));
  if (text.size() > kMaxBytes)
    throw ConfigError(path, 0, "", "too large for a config (more than 1 MiB): not a thom config?");
  return parse_config(path, text);
}

}  // namespace thom
