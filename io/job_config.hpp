// A job as the user writes it: an INI file with [manipulator], [search], [output] and an
// optional [sweep] section (format: io/FORMAT.md). Any mistake is reported as one line
// naming the file, the line and the key.
#pragma once

#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/dh_section.hpp"
#include "model/parameters.hpp"
#include "search/settings.hpp"
#include "search/sweep.hpp"

namespace thom {

struct JobConfig {
  std::string path;  // the .cfg file as given
  std::string text;  // its whole text (stored in the result file)
  Parameters manipulator;
  SearchSettings search;
  double singular_set_precision = 0.0;  // 0: no singular-set covering in the output
  std::uint64_t item_budget = 20000;    // [search] item_budget: boxes a work unit may process
                                        // before it is cut and its rest queued; 0: no budget
  std::string output;                   // [output] file; empty: <config stem>.h5
  double flush_seconds = 10.0;          // result file rewritten at least this often
  double checkpoint_seconds = 60.0;     // outstanding work saved at least this often
  SweepSpec sweep;
  int verify = 0;  // [sweep] verify: point designs solved in every proved sweep cell
  int witnesses = 0;  // [sweep] witnesses: point designs solved in every boundary leaf
  std::optional<DhConfig> dh;  // [dh]: the robot as a DH table; `manipulator` is its conversion
};

/// "FILE:LINE: key 'KEY': MESSAGE" (line 0 when the whole file is at fault).
class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& file, int line, const std::string& key, const std::string& message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }
  const std::string& key() const { return key_; }

 private:
  std::string file_;
  int line_;
  std::string key_;
};

/// Parses config text; `path` is used in messages only.
JobConfig parse_config(const std::string& path, const std::string& text);
/// Reads and parses a config file.
JobConfig load_config(const std::string& path);

}  // namespace thom
