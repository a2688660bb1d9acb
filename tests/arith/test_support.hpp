// Small helpers shared by the arith tests: running thom code under the rounding guard,
// and counting checked cases without flooding the log when something breaks.
#pragma once

#include <gtest/gtest.h>

#include <cstdio>
#include <string>
#include <utility>

#include "arith/rounding.hpp"

namespace thom_test {

/// thom's interval code may only run under an UpwardRounding guard; the tests compute
/// thom's results through this and everything else (MPFR, random draws) outside it.
template <class F>
auto upward(F&& f) {
  thom::UpwardRounding guard;
  return std::forward<F>(f)();
}

/// Counts the cases of one property; the first few failures are reported in full, and
/// the test fails if any case failed. Prints the number of cases checked.
class CaseLog {
 public:
  explicit CaseLog(std::string what) : what_(std::move(what)) {}
  CaseLog(const CaseLog&) = delete;
  CaseLog& operator=(const CaseLog&) = delete;
  ~CaseLog() {
    std::printf("[arith] %s: %lld cases checked, %lld failed\n", what_.c_str(), cases_,
                failures_);
    EXPECT_EQ(failures_, 0) << what_;
  }

  /// `detail` is only called on failure (it formats the case).
  template <class Detail>
  void check(bool ok, Detail&& detail) {
    ++cases_;
    if (ok) return;
    if (++failures_ <= kShown) ADD_FAILURE() << what_ << ": " << detail();
  }

  long long cases() const { return cases_; }

 private:
  static constexpr long long kShown = 8;
  std::string what_;
  long long cases_ = 0;
  long long failures_ = 0;
};

}  // namespace thom_test
