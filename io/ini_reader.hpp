// The INI layer of the config format: `[section]` headers, `key = value` lines and
// comments, with the line of everything kept for error messages. It knows nothing of
// thom's sections and keys (job_config.cpp does).
#pragma once

#include <string>
#include <vector>

namespace thom {

struct IniEntry {
  std::string section;
  std::string key;
  std::string value;  // trimmed, comment removed, never empty
  int line = 0;
};

struct IniSection {
  std::string name;
  int line = 0;  // of its first header
};

struct IniDocument {
  std::vector<IniSection> sections;  // in order of first appearance
  std::vector<IniEntry> entries;     // in file order
};

/// Splits `text` into sections and entries. Throws ConfigError (naming `file`) for a
/// malformed line, a key outside any section, a missing value or a key given twice in
/// the same section.
IniDocument read_ini(const std::string& file, const std::string& text);

}  // namespace thom
