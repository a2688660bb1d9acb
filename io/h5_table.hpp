// Datasets as tables (rows along the first axis, every row of the same shape) and
// attributes, in the few types the result file uses. Every dataset is chunked and
// extendible along its first axis, even with 0 rows, as io/FORMAT.md promises.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/h5_handle.hpp"

namespace thom::h5 {

/// The file is HDF5 but not laid out as expected (or could not be read): the message
/// names the object.
class LayoutError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An HDF5 call failed while writing.
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

template <class T>
struct Table {
  using value_type = T;
  std::vector<hsize_t> row_shape;  // dimensions after the first
  std::vector<T> values;           // row-major

  explicit Table(std::vector<hsize_t> shape = {}) : row_shape(std::move(shape)) {}
  std::size_t row_size() const {
    std::size_t n = 1;
    for (const hsize_t d : row_shape) n *= d;
    return n;
  }
  std::size_t rows() const { return row_size() == 0 ? 0 : values.size() / row_size(); }
  const T* row(std::size_t i) const { return values.data() + i * row_size(); }
};

/// A new file (truncating any old one) whose close fails if objects are still open, so
/// that a successful close means everything reached the file.
Handle create_file(const std::string& path);
/// Read-only: reading never modifies the file.
Handle open_file(const std::string& path);

/// Creates a group (and its parents) so attributes can be attached to it.
void create_group(hid_t file, const std::string& path);
bool exists(hid_t file, const std::string& path);

template <class T>
void write_table(hid_t file, const std::string& path, const Table<T>& t);
/// Throws LayoutError if missing, of another rank, row shape or kind of number.
template <class T>
Table<T> read_table(hid_t file, const std::string& path, const std::vector<hsize_t>& row_shape);

/// Scalar attributes of the object at `object` ("/" for the root).
void write_attribute(hid_t file, const std::string& object, const std::string& name, const std::string& value);
inline void write_attribute(hid_t file, const std::string& object, const std::string& name, const char* value) {
  write_attribute(file, object, name, std::string(value));
}
template <class T>
void write_attribute(hid_t file, const std::string& object, const std::string& name, T value);

bool has_attribute(hid_t file, const std::string& object, const std::string& name);
/// Throws LayoutError for a variable-length string, whose bytes HDF5 reads unchecked.
std::string read_string_attribute(hid_t file, const std::string& object, const std::string& name);
bool is_variable_string_attribute(hid_t file, const std::string& object, const std::string& name);
template <class T>
T read_attribute(hid_t file, const std::string& object, const std::string& name);

}  // namespace thom::h5
