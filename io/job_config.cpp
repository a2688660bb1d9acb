#include "io/job_config.hpp"

#include <sys/stat.h>

#include <array>
#include <cctype>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "arith/decimal.hpp"
#include "io/config_values.hpp"
#include "io/ini_reader.hpp"
#include "io/parameter_index.hpp"

namespace thom {
namespace {

constexpr std::array<const char*, 4> kSections = {"manipulator", "search", "output", "sweep"};
constexpr std::array<const char*, 10> kSearchKeys = {
    "theta2", "theta3", "cusp_precision", "node_precision", "band_width",
    "newton", "cusps", "nodes", "singular_set_precision", "item_budget"};
constexpr std::array<const char*, 3> kOutputKeys = {"file", "flush_seconds", "checkpoint_seconds"};
constexpr int kRequired = 4;  // d2, d3, d4, r2 (the first four of Parameters::kNames)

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
  if (key == "refine_depth" || key == "verify") return "sweep";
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
  at.fail("expected 'hansen-sengupta' or 'krawczyk', got '" + v + "'");
}

void read_search(JobConfig& c, const ConfigSite& at, const std::string& v) {
  SearchSettings& s = c.search;
  const std::string& k = at.key;
  if (k == "theta2") s.theta2 = read_joint_range(at, v);
  else if (k == "theta3") s.theta3 = read_joint_range(at, v);
  else if (k == "cusp_precision") s.cusp_precision = read_positive(at, v);
  else if (k == "node_precision") s.node_precision = read_positive(at, v);
  else if (k == "band_width") s.band_width = read_positive(at, v);
  else if (k == "newton") s.newton = read_newton(at, v);
  else if (k == "cusps") s.search_cusps = read_yes_no(at, v);
  else if (k == "nodes") s.search_nodes = read_yes_no(at, v);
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

void read_sweep(JobConfig& c, const ConfigSite& at, const std::string& v) {
  if (at.key == "refine_depth") {
    c.sweep.refine_depth = read_integer(at, v, 0);
    return;
  }
  if (at.key == "verify") {
    c.verify = read_integer(at, v, 0);
    return;
  }
  const int p = parameter_index(at.key);
  if (p < 0) unknown_key(at, "sweep");
  const SweepRange r = read_sweep_range(at, v);
  c.sweep.axes.push_back({p, r.range, r.cells});
}

}  // namespace

JobConfig parse_config(const std::string& path, const std::string& text) {
  const IniDocument doc = read_ini(path, text);
  int manipulator_line = 0;
  for (const IniSection& s : doc.sections) {
    if (!listed(kSections, s.name))
      throw ConfigError(path, s.line, "[" + s.name + "]",
                        "unknown section (expected [manipulator], [search], [output] or [sweep])");
    if (s.name == "manipulator") manipulator_line = s.line;
  }

  JobConfig c;
  c.path = path;
  c.text = text;
  c.search.theta2 = c.search.theta3 = default_joint_range();
  std::array<bool, 7> given{};
  for (const IniEntry& e : doc.entries) {
    const ConfigSite at{path, e.line, e.key};
    if (e.section == "manipulator") {
      const int p = parameter_index(e.key);
      if (p < 0) unknown_key(at, e.section);
      c.manipulator[p] = read_number_or_interval(at, e.value);
      given[p] = true;
    } else if (e.section == "search") {
      read_search(c, at, e.value);
    } else if (e.section == "output") {
      read_output(c, at, e.value);
    } else {
      read_sweep(c, at, e.value);
    }
  }
  // A swept parameter takes its range from [sweep], whatever [manipulator] says.
  for (const SweepAxis& a : c.sweep.axes) {
    c.manipulator[a.parameter] = a.range;
    given[a.parameter] = true;
  }
  for (int p = 0; p < kRequired; ++p)
    if (!given[p])
      throw ConfigError(path, manipulator_line, std::string(Parameters::kNames[p]),
                        "missing (required in [manipulator])");
  return c;
}

JobConfig load_config(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    throw ConfigError(path, 0, "", std::string("cannot read: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw ConfigError(path, 0, "", "cannot read: is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw ConfigError(path, 0, "", std::string("cannot read: ") + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw ConfigError(path, 0, "", "cannot read: read error");
  return parse_config(path, text.str());
}

}  // namespace thom
