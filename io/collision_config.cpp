#include "io/collision_config.hpp"

#include <cctype>
#include <map>
#include <optional>
#include <set>

#include "io/config_values.hpp"
#include "io/job_config.hpp"

namespace thom {
namespace {

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

bool is_path_section(const std::string& name) { return name.rfind("path ", 0) == 0; }

bool valid_name(const std::string& s) {
  if (s.empty()) return false;
  for (const char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

// Splits at commas outside brackets ("[a, b]" stays whole).
std::vector<std::string> split_top(const std::string& s, char sep) {
  std::vector<std::string> out;
  std::string cur;
  int depth = 0;
  for (const char c : s) {
    if (c == '[') ++depth;
    if (c == ']') --depth;
    if (c == sep && depth == 0) {
      out.push_back(trim(cur));
      cur.clear();
    } else {
      cur += c;
    }
  }
  out.push_back(trim(cur));
  return out;
}

// Whitespace-separated tokens, an interval "[a, b]" being one token.
std::vector<std::string> tokens(const std::string& s) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i < s.size()) {
    if (std::isspace(static_cast<unsigned char>(s[i]))) {
      ++i;
      continue;
    }
    std::size_t j = i;
    if (s[i] == '[') {
      j = s.find(']', i);
      j = j == std::string::npos ? s.size() : j + 1;
    } else {
      while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j]))) ++j;
    }
    out.push_back(s.substr(i, j - i));
    i = j;
  }
  return out;
}

Vec3I read_point(const ConfigSite& at, const std::string& text, const char* what) {
  const std::vector<std::string> t = tokens(text);
  if (t.size() != 3)
    at.fail(std::string("malformed ") + what + " '" + text + "' (expected three coordinates 'x y z')");
  return {read_number_or_interval(at, t[0]), read_number_or_interval(at, t[1]), read_number_or_interval(at, t[2])};
}

Interval read_radius(const ConfigSite& at, const std::string& text) {
  const Interval r = read_number_or_interval(at, text);
  if (lo(r) < 0.0) at.fail("negative radius '" + text + "'");
  return r;
}

// "x1 y1 z1, x2 y2 z2, RADIUS"
void read_capsule(const ConfigSite& at, const std::string& text, CapsuleSpec& c) {
  const std::vector<std::string> parts = split_top(text, ',');
  if (parts.size() != 3)
    at.fail("expected 'x1 y1 z1, x2 y2 z2, RADIUS', got '" + text + "'");
  c.a = read_point(at, parts[0], "point");
  c.b = read_point(at, parts[1], "point");
  c.radius = read_radius(at, parts[2]);
}

Body read_body(const ConfigSite& at, const std::string& s) {
  if (s == "base") return Body::Base;
  if (s == "link1") return Body::Link1;
  if (s == "link2") return Body::Link2;
  if (s == "link3") return Body::Link3;
  at.fail("unknown body '" + s + "' (expected base, link1, link2 or link3)");
}

PairMethod read_method(const ConfigSite& at, const std::string& v) {
  if (v == "plane") return PairMethod::Plane;
  if (v == "subsegments") return PairMethod::SubSegments;
  at.fail("expected 'plane' or 'subsegments', got '" + v + "'");
}

}  // namespace

bool is_collision_section(const std::string& name) {
  return name == "solids" || name == "obstacles" || name == "collision" || is_path_section(name);
}

std::shared_ptr<const CollisionSpec> read_collision(const std::string& path, const IniDocument& doc,
                                                    const Parameters& manipulator) {
  bool any = false;
  int first_line = 0;
  for (const IniSection& s : doc.sections)
    if (is_collision_section(s.name)) {
      if (!any) first_line = s.line;
      any = true;
      if (is_path_section(s.name) && !valid_name(trim(s.name.substr(5))))
        throw ConfigError(path, s.line, "[" + s.name + "]",
                          "a path's name is letters, digits and '_' (expected '[path NAME]')");
    }
  if (!any) return nullptr;

  auto spec = std::make_shared<CollisionSpec>();
  std::vector<CapsuleSpec> solids, obstacles;
  std::map<std::string, int> name_line;  // every capsule name and where it was given
  auto claim = [&](const ConfigSite& at, const std::string& name) {
    if (!valid_name(name)) at.fail("a solid's name is letters, digits and '_'");
    const auto [it, fresh] = name_line.emplace(name, at.line);
    if (!fresh) at.fail("name already used (line " + std::to_string(it->second) + ")");
  };
  std::optional<Interval> link_radius;
  int link_radius_line = 0;
  const IniEntry* pairs_entry = nullptr;
  std::map<std::string, PathSpec> paths;
  std::vector<std::string> path_order;

  for (const IniEntry& e : doc.entries) {
    const ConfigSite at{path, e.line, e.key};
    if (e.section == "solids") {
      if (e.key == "link_radius") {
        link_radius = read_radius(at, e.value);
        link_radius_line = e.line;
        continue;
      }
      claim(at, e.key);
      const std::size_t colon = e.value.find(':');
      if (colon == std::string::npos) at.fail("expected 'BODY: x1 y1 z1, x2 y2 z2, RADIUS', got '" + e.value + "'");
      CapsuleSpec c;
      c.name = e.key;
      c.body = read_body(at, trim(e.value.substr(0, colon)));
      read_capsule(at, trim(e.value.substr(colon + 1)), c);
      solids.push_back(c);
    } else if (e.section == "obstacles") {
      claim(at, e.key);
      CapsuleSpec c;
      c.name = e.key;
      c.body = Body::Base;
      c.obstacle = true;
      read_capsule(at, e.value, c);
      obstacles.push_back(c);
    } else if (e.section == "collision") {
      if (e.key == "pairs") pairs_entry = &e;
      else if (e.key == "precision") spec->precision = read_positive(at, e.value);
      else if (e.key == "singular_precision") spec->singular_precision = read_positive(at, e.value);
      else if (e.key == "theta1") spec->theta1 = read_joint_range(at, e.value);
      else if (e.key == "method") spec->method = read_method(at, e.value);
      else at.fail("unknown key in [collision] (expected pairs, precision, singular_precision, theta1 or method)");
    } else if (is_path_section(e.section)) {
      const std::string name = trim(e.section.substr(5));
      if (e.key != "waypoints") at.fail("unknown key in [" + e.section + "] (expected waypoints)");
      PathSpec p;
      p.name = name;
      for (const std::string& w : split_top(e.value, ',')) p.waypoints.push_back(read_point(at, w, "waypoint"));
      if (p.waypoints.size() < 2) at.fail("a path needs at least two waypoints 't1 t2 t3, t1 t2 t3'");
      paths[name] = p;
      path_order.push_back(name);
    }
  }
  for (const IniSection& s : doc.sections)
    if (is_path_section(s.name) && !paths.count(trim(s.name.substr(5))))
      throw ConfigError(path, s.line, "[" + s.name + "]", "missing key 'waypoints'");

  spec->solids = solids;
  if (link_radius) {
    for (const CapsuleSpec& c : stick_figure(manipulator.d2, manipulator.d3, manipulator.d4, manipulator.r2,
                                             manipulator.r3, *link_radius)) {
      if (name_line.count(c.name))
        throw ConfigError(path, name_line[c.name], c.name,
                          "name of a stick-figure piece of link_radius (line " + std::to_string(link_radius_line) + ")");
      spec->solids.push_back(c);
    }
  }
  spec->solids.insert(spec->solids.end(), obstacles.begin(), obstacles.end());
  std::map<std::string, int> index;
  for (std::size_t i = 0; i < spec->solids.size(); ++i) index[spec->solids[i].name] = static_cast<int>(i);

  if (pairs_entry) {
    const ConfigSite at{path, pairs_entry->line, pairs_entry->key};
    std::set<std::array<int, 2>> seen;
    for (const std::string& item : split_top(pairs_entry->value, ',')) {
      const std::vector<std::string> t = tokens(item);
      if (t.size() != 2) at.fail("malformed pair '" + item + "' (expected 'SOLID SOLID', pairs separated by commas)");
      for (const std::string& n : t)
        if (!index.count(n)) at.fail("unknown solid '" + n + "'");
      if (t[0] == t[1]) at.fail("a pair of one solid with itself ('" + item + "')");
      std::array<int, 2> p = {index[t[0]], index[t[1]]};
      if (p[0] > p[1]) std::swap(p[0], p[1]);
      if (!seen.insert(p).second) at.fail("pair '" + item + "' given twice");
      spec->pairs.push_back(p);
    }
  } else {
    spec->pairs = default_pairs(spec->solids);
  }
  if (spec->pairs.empty())
    throw ConfigError(path, first_line, "[collision]",
                      "no pair of capsules to test (add [solids], link_radius or [obstacles], or list pairs)");
  if (static_cast<int>(spec->pairs.size()) > kMaxPairs)
    throw ConfigError(path, pairs_entry ? pairs_entry->line : first_line, "pairs",
                      std::to_string(spec->pairs.size()) + " pairs; at most " + std::to_string(kMaxPairs));
  for (const std::string& n : path_order) spec->paths.push_back(paths[n]);
  return spec;
}

}  // namespace thom
