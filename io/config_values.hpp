// Values of the config format (numbers, intervals, yes/no, sweep ranges), each read
// with the place it came from so that a bad value is reported as FILE:LINE: key 'KEY'.
#pragma once

#include <string>

#include "arith/interval.hpp"

namespace thom {

/// Where a value was written.
struct ConfigSite {
  std::string file;
  int line = 0;
  std::string key;

  [[noreturn]] void fail(const std::string& message) const;
};

/// A decimal literal as the tightest interval containing it.
Interval read_number(const ConfigSite& at, const std::string& value);
/// "[lo, hi]" as [lo(lo), hi(hi)]: the tightest interval containing both decimals.
Interval read_interval(const ConfigSite& at, const std::string& value);
/// An interval of a joint angle: as read_interval, and no wider than 2π.
Interval read_joint_range(const ConfigSite& at, const std::string& value);
/// A number or an interval.
Interval read_number_or_interval(const ConfigSite& at, const std::string& value);
/// A number > 0, as a double inside its enclosure.
double read_positive(const ConfigSite& at, const std::string& value);
/// A whole number ≥ `min`.
int read_integer(const ConfigSite& at, const std::string& value, int min);
/// "yes" or "no".
bool read_yes_no(const ConfigSite& at, const std::string& value);

struct SweepRange {
  Interval range;
  int cells = 1;
};
/// "[lo, hi] / n" with n ≥ 1.
SweepRange read_sweep_range(const ConfigSite& at, const std::string& value);

}  // namespace thom
