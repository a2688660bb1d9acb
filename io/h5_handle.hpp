// Owning HDF5 identifiers and HDF5's error stack, for the result file code. Internal to
// io: nothing outside includes HDF5.
#pragma once

#include <hdf5.h>

#include <string>

namespace thom::h5 {

/// An HDF5 identifier closed (reference dropped) when it goes out of scope.
class Handle {
 public:
  Handle() = default;
  explicit Handle(hid_t id) : id_(id) {}
  Handle(Handle&& o) noexcept : id_(o.id_) { o.id_ = -1; }
  Handle& operator=(Handle&& o) noexcept;
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }
  /// Gives up ownership (e.g. to close a file explicitly and check the result).
  hid_t release();
  void reset();

 private:
  hid_t id_ = -1;
};

/// Turns off HDF5's printing of its error stack (thom reports errors itself).
void silence_errors();

/// The innermost message on HDF5's error stack, on one line ("" if none).
std::string last_error();

}  // namespace thom::h5
