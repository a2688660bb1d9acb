#include "io/dh_section.hpp"

#include <array>
#include <map>

#include "io/config_values.hpp"
#include "io/job_config.hpp"

namespace thom {

DhConfig read_dh_section(const std::string& path, int header_line, const std::vector<IniEntry>& entries) {
  DhConfig out;
  out.line = header_line;
  std::map<std::string, const IniEntry*> given;
  for (const IniEntry& e : entries) {
    static const std::array<const char*, 6> keys = {"convention", "angles", "joint1", "joint2", "joint3", "tip"};
    bool known = false;
    for (const char* k : keys) known = known || e.key == k;
    if (!known)
      throw ConfigError(path, e.line, e.key,
                        "unknown key in [dh] (expected convention, angles, joint1, joint2, joint3, tip)");
    given[e.key] = &e;
  }
  auto site = [&](const std::string& key) {
    const auto it = given.find(key);
    return ConfigSite{path, it == given.end() ? header_line : it->second->line, key};
  };
  if (!given.count("convention"))
    site("convention").fail("missing (required in [dh]: classic or modified)");
  const std::string conv = given["convention"]->value;
  if (conv == "classic" || conv == "standard") out.table.convention = DhConvention::Classic;
  else if (conv == "modified") out.table.convention = DhConvention::Modified;
  else site("convention").fail("expected 'classic' (or 'standard') or 'modified', got '" + conv + "'");
  bool degrees = false;
  if (given.count("angles")) {
    const std::string v = given["angles"]->value;
    if (v == "degrees") degrees = true;
    else if (v != "radians") site("angles").fail("expected 'radians' or 'degrees', got '" + v + "'");
  }
  auto angle = [&](const ConfigSite& at, const std::string& text, const char* what) {
    const DhAngleText a = parse_dh_angle(text, degrees);
    if (!a.ok) at.fail(std::string(what) + ": " + a.error);
    return a.angle;
  };
  for (int j = 0; j < 3; ++j) {
    const std::string key = "joint" + std::to_string(j + 1);
    const ConfigSite at = site(key);
    if (!given.count(key)) at.fail("missing (required in [dh]: a, alpha, d, theta_offset)");
    const std::vector<std::string> f = split_dh_fields(given[key]->value);
    if (f.size() != 4)
      at.fail("expected 4 values 'a, alpha, d, theta_offset', got " + std::to_string(f.size()) + ": '" +
              given[key]->value + "'");
    DhRow& row = out.table.joints[j];
    row.a = read_number_or_interval(at, f[0]);
    row.alpha = angle(at, f[1], "alpha");
    row.d = read_number_or_interval(at, f[2]);
    row.theta = angle(at, f[3], "theta_offset");
  }
  if (given.count("tip")) {
    const ConfigSite at = site("tip");
    const std::vector<std::string> f = split_dh_fields(given["tip"]->value);
    if (f.size() != 3) at.fail("expected 3 values 'x, y, z' (the tool point in frame 3), got '" + given["tip"]->value + "'");
    for (int i = 0; i < 3; ++i) out.table.tip[i] = read_number_or_interval(at, f[i]);
  }
  try {
    out.conversion = convert_dh(out.table);
  } catch (const DhError& e) {
    std::string msg = e.what();
    if (e.key() == "tip" && !given.count("tip"))
      msg += out.table.convention == DhConvention::Modified
                 ? " (the modified convention needs the tool point: tip = x, y, z in frame 3)"
                 : " (give the tool point: tip = x, y, z in frame 3)";
    site(e.key()).fail(msg);
  }
  return out;
}

}  // namespace thom
