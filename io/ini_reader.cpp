#include "io/ini_reader.hpp"

#include <map>
#include <sstream>
#include <utility>

#include "io/job_config.hpp"

namespace thom {
namespace {

bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && is_space(s[a])) ++a;
  while (b > a && is_space(s[b - 1])) --b;
  return s.substr(a, b - a);
}

// A comment starts with '#' or ';' at the start of the line or after white space, so a
// stray character inside a value ("1#2") is a bad value, not a silent truncation.
std::string strip_comment(const std::string& line) {
  for (std::size_t i = 0; i < line.size(); ++i)
    if ((line[i] == '#' || line[i] == ';') && (i == 0 || is_space(line[i - 1])))
      return line.substr(0, i);
  return line;
}

}  // namespace

IniDocument read_ini(const std::string& file, const std::string& text) {
  IniDocument doc;
  std::map<std::pair<std::string, std::string>, int> first_line;  // (section, key) -> line
  std::map<std::string, bool> seen_section;
  std::string section;
  bool in_section = false;
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  while (std::getline(in, raw)) {
    ++line;
    if (line == 1 && raw.rfind("\xEF\xBB\xBF", 0) == 0) raw.erase(0, 3);  // UTF-8 BOM
    const std::string s = trim(strip_comment(raw));
    if (s.empty()) continue;
    if (s.front() == '[') {
      if (s.back() != ']' || s.size() < 3)
        throw ConfigError(file, line, s, "malformed section header (expected '[name]')");
      section = trim(s.substr(1, s.size() - 2));
      in_section = true;
      if (!seen_section[section]) {
        seen_section[section] = true;
        doc.sections.push_back({section, line});
      }
      continue;
    }
    const std::size_t eq = s.find('=');
    if (eq == std::string::npos) throw ConfigError(file, line, s, "expected 'key = value'");
    IniEntry e{section, trim(s.substr(0, eq)), trim(s.substr(eq + 1)), line};
    if (e.key.empty()) throw ConfigError(file, line, "", "missing key name before '='");
    if (!in_section) throw ConfigError(file, line, e.key, "outside any [section]");
    if (e.value.empty()) throw ConfigError(file, line, e.key, "missing value");
    const auto [it, fresh] = first_line.emplace(std::make_pair(section, e.key), line);
    if (!fresh)
      throw ConfigError(file, line, e.key,
                        "duplicate key (first set on line " + std::to_string(it->second) + ")");
    doc.entries.push_back(std::move(e));
  }
  return doc;
}

}  // namespace thom
