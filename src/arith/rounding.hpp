// Rounding mode control. thom's interval arithmetic uses Boost.Interval's "opposite"
// policy: every bound is computed rounding upward (lower bounds as -(-a op b)), so the
// mode is switched once per solver call instead of twice per operation.
#pragma once

#include <cfenv>

namespace thom {

/// Sets the FPU to round upward for its lifetime and restores the previous mode after.
/// Every piece of code that computes with `Interval` must run inside one.
class UpwardRounding {
 public:
  UpwardRounding() : saved_(std::fegetround()) { std::fesetround(FE_UPWARD); }
  ~UpwardRounding() { std::fesetround(saved_); }
  UpwardRounding(const UpwardRounding&) = delete;
  UpwardRounding& operator=(const UpwardRounding&) = delete;

 private:
  int saved_;
};

inline bool rounding_is_upward() { return std::fegetround() == FE_UPWARD; }

}  // namespace thom
