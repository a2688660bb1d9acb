#include "io/ini_reader.hpp"

#include <map>
#include <sstream>
#include <utility>

#include "io/job_config.hpp"
#include "io/message_text.hpp"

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

// The text must be UTF-8 without NUL bytes (the result file stores it as a UTF-8
// string): a UTF-16 or binary file is refused at the first byte that shows it.
void check_text(const std::string& file, const std::string& text) {
  if (text.rfind("\xFF\xFE", 0) == 0 || text.rfind("\xFE\xFF", 0) == 0)
    throw ConfigError(file, 1, "", "UTF-16 text: save the config as UTF-8 (or plain ASCII)");
  int line = 1;
  std::size_t column = 1;
  for (std::size_t i = 0; i < text.size(); ++i, ++column) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++line;
      column = 0;
      continue;
    }
    if (c == 0)
      throw ConfigError(file, line, "", "a NUL byte at column " + std::to_string(column) +
                                            ": not a text file (UTF-16?)");
    if (c < 0x80) continue;
    // A UTF-8 sequence: a lead byte, then 1 to 3 continuation bytes, shortest form.
    const int more = c >= 0xC2 && c <= 0xDF ? 1 : c >= 0xE0 && c <= 0xEF ? 2 : c >= 0xF0 && c <= 0xF4 ? 3 : -1;
    bool ok = more > 0 && i + more < text.size();
    for (int k = 1; ok && k <= more; ++k)
      ok = i + k < text.size() && (static_cast<unsigned char>(text[i + k]) & 0xC0) == 0x80;
    if (ok && more == 2) {
      const auto c1 = static_cast<unsigned char>(text[i + 1]);
      ok = !(c == 0xE0 && c1 < 0xA0) && !(c == 0xED && c1 > 0x9F);  // overlong, surrogates
    } else if (ok && more == 3) {
      const auto c1 = static_cast<unsigned char>(text[i + 1]);
      ok = !(c == 0xF0 && c1 < 0x90) && !(c == 0xF4 && c1 > 0x8F);
    }
    if (!ok)
      throw ConfigError(file, line, "", "not UTF-8 text (byte " + excerpt(text.substr(i, 1)) + " at column " +
                                            std::to_string(column) + ")");
    i += more;
  }
}

}  // namespace

IniDocument read_ini(const std::string& file, const std::string& text) {
  check_text(file, text);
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
