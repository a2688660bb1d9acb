// The config section [dh] (io/FORMAT.md): a robot as the Denavit–Hartenberg table of
// its first three joints, read and converted to thom's parameters (io/dh_table.hpp).
#pragma once

#include <string>
#include <vector>

#include "io/dh_table.hpp"
#include "io/ini_reader.hpp"

namespace thom {

struct DhConfig {
  DhTable table;
  DhConversion conversion;
  int line = 0;  // of the [dh] header
};

/// The entries of section [dh] (in file order; `header_line` for a missing key) as a
/// table and its conversion. Throws ConfigError naming the line and the key.
DhConfig read_dh_section(const std::string& path, int header_line, const std::vector<IniEntry>& entries);

}  // namespace thom
