#include "io/h5_table.hpp"

#include <algorithm>

namespace thom::h5 {
namespace {

template <class T>
struct Type;
template <>
struct Type<double> {
  static hid_t memory() { return H5T_NATIVE_DOUBLE; }
  static hid_t stored() { return H5T_IEEE_F64LE; }
  static constexpr H5T_class_t kind = H5T_FLOAT;
};
template <>
struct Type<std::int8_t> {
  static hid_t memory() { return H5T_NATIVE_INT8; }
  static hid_t stored() { return H5T_STD_I8LE; }
  static constexpr H5T_class_t kind = H5T_INTEGER;
};
template <>
struct Type<std::int32_t> {
  static hid_t memory() { return H5T_NATIVE_INT32; }
  static hid_t stored() { return H5T_STD_I32LE; }
  static constexpr H5T_class_t kind = H5T_INTEGER;
};
template <>
struct Type<std::uint64_t> {
  static hid_t memory() { return H5T_NATIVE_UINT64; }
  static hid_t stored() { return H5T_STD_U64LE; }
  static constexpr H5T_class_t kind = H5T_INTEGER;
};

[[noreturn]] void write_failed(const std::string& what) {
  const std::string why = last_error();
  throw WriteError(what + (why.empty() ? "" : " (" + why + ")"));
}

Handle check(hid_t id, const std::string& what) {
  if (id < 0) write_failed(what);
  return Handle(id);
}

// Link creation that makes missing parent groups.
Handle parents_property() {
  Handle p = check(H5Pcreate(H5P_LINK_CREATE), "property list");
  H5Pset_create_intermediate_group(p.get(), 1);
  return p;
}

// Strings are fixed-length: their bytes then sit in the (checksummed) attribute message.
// A variable-length string lives in a global heap, which HDF5 reads without a checksum:
// one damaged byte there crashed --resume (io/FORMAT.md, "HDF5 result file").
Handle utf8_string_type(std::size_t bytes) {
  Handle t = check(H5Tcopy(H5T_C_S1), "string type");
  H5Tset_size(t.get(), bytes + 1);
  H5Tset_strpad(t.get(), H5T_STR_NULLTERM);
  H5Tset_cset(t.get(), H5T_CSET_UTF8);
  return t;
}

std::string shape_text(const std::vector<hsize_t>& d, bool first_free) {
  std::string s = "[";
  for (std::size_t i = 0; i < d.size(); ++i) {
    if (i) s += ",";
    s += first_free && i == 0 ? "N" : std::to_string(d[i]);
  }
  return s + "]";
}

}  // namespace

Handle create_file(const std::string& path) {
  Handle fapl = check(H5Pcreate(H5P_FILE_ACCESS), "property list");
  H5Pset_fclose_degree(fapl.get(), H5F_CLOSE_SEMI);
  // The 1.10 file format at least: its object headers and chunk indexes carry checksums
  // (1.8 indexes chunks with unchecksummed version-1 B-trees).
  H5Pset_libver_bounds(fapl.get(), H5F_LIBVER_V110, H5F_LIBVER_LATEST);
  return check(H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get()), "cannot create " + path);
}

Handle open_file(const std::string& path) { return Handle(H5Fopen(path.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT)); }

void create_group(hid_t file, const std::string& path) {
  if (exists(file, path)) return;
  Handle lcpl = parents_property();
  check(H5Gcreate2(file, path.c_str(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT), "cannot create group " + path);
}

bool exists(hid_t file, const std::string& path) {
  if (path == "/") return true;
  // Each parent must exist before a link in it can be tested.
  for (std::size_t i = path.find('/', 1);; i = path.find('/', i + 1)) {
    const std::string prefix = path.substr(0, i);
    if (H5Lexists(file, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    if (i == std::string::npos) return true;
  }
}

template <class T>
void write_table(hid_t file, const std::string& path, const Table<T>& t) {
  std::vector<hsize_t> dims = {static_cast<hsize_t>(t.rows())};
  dims.insert(dims.end(), t.row_shape.begin(), t.row_shape.end());
  std::vector<hsize_t> max = dims, chunk = dims;
  max[0] = H5S_UNLIMITED;
  // Chunks of about 64 KiB, at least one row, never larger than needed.
  const std::size_t row_bytes = std::max<std::size_t>(1, t.row_size() * sizeof(T));
  chunk[0] = std::clamp<hsize_t>(dims[0], 1, std::max<std::size_t>(1, 65536 / row_bytes));
  for (std::size_t i = 1; i < chunk.size(); ++i) chunk[i] = std::max<hsize_t>(1, chunk[i]);

  Handle space = check(H5Screate_simple(static_cast<int>(dims.size()), dims.data(), max.data()),
                       "dataspace of " + path);
  Handle dcpl = check(H5Pcreate(H5P_DATASET_CREATE), "property list");
  if (H5Pset_chunk(dcpl.get(), static_cast<int>(chunk.size()), chunk.data()) < 0)
    write_failed("chunks of " + path);
  // A checksum per chunk: damaged numbers fail to read instead of being resumed from.
  if (H5Pset_fletcher32(dcpl.get()) < 0) write_failed("checksum of " + path);
  Handle lcpl = parents_property();
  Handle d = check(H5Dcreate2(file, path.c_str(), Type<T>::stored(), space.get(), lcpl.get(), dcpl.get(),
                              H5P_DEFAULT),
                   "cannot create " + path);
  if (!t.values.empty() &&
      H5Dwrite(d.get(), Type<T>::memory(), H5S_ALL, H5S_ALL, H5P_DEFAULT, t.values.data()) < 0)
    write_failed("cannot write " + path);
}

template <class T>
Table<T> read_table(hid_t file, const std::string& path, const std::vector<hsize_t>& row_shape) {
  const std::vector<hsize_t> expected = [&] {
    std::vector<hsize_t> e = {0};
    e.insert(e.end(), row_shape.begin(), row_shape.end());
    return e;
  }();
  if (!exists(file, path)) throw LayoutError("dataset '" + path + "' is missing");
  Handle d(H5Dopen2(file, path.c_str(), H5P_DEFAULT));
  if (!d.valid()) throw LayoutError("'" + path + "' is not a readable dataset");
  Handle type(H5Dget_type(d.get()));
  if (!type.valid() || H5Tget_class(type.get()) != Type<T>::kind)
    throw LayoutError("dataset '" + path + "' holds the wrong kind of numbers");
  Handle space(H5Dget_space(d.get()));
  const int rank = space.valid() ? H5Sget_simple_extent_ndims(space.get()) : -1;
  std::vector<hsize_t> dims(std::max(rank, 0));
  if (rank > 0) H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  if (rank != static_cast<int>(expected.size()) || !std::equal(dims.begin() + 1, dims.end(), expected.begin() + 1))
    throw LayoutError("dataset '" + path + "' has shape " + shape_text(dims, false) + ", expected " +
                      shape_text(expected, true));
  Table<T> t(row_shape);
  t.values.resize(dims[0] * t.row_size());
  if (!t.values.empty() &&
      H5Dread(d.get(), Type<T>::memory(), H5S_ALL, H5S_ALL, H5P_DEFAULT, t.values.data()) < 0)
    throw LayoutError("dataset '" + path + "' cannot be read (" + last_error() + ")");
  return t;
}

void write_attribute(hid_t file, const std::string& object, const std::string& name, const std::string& value) {
  Handle type = utf8_string_type(value.size());
  Handle space = check(H5Screate(H5S_SCALAR), "dataspace");
  Handle a = check(H5Acreate_by_name(file, object.c_str(), name.c_str(), type.get(), space.get(), H5P_DEFAULT,
                                     H5P_DEFAULT, H5P_DEFAULT),
                   "cannot create attribute " + object + " " + name);
  if (H5Awrite(a.get(), type.get(), value.c_str()) < 0) write_failed("cannot write attribute " + name);
}

template <class T>
void write_attribute(hid_t file, const std::string& object, const std::string& name, T value) {
  Handle space = check(H5Screate(H5S_SCALAR), "dataspace");
  Handle a = check(H5Acreate_by_name(file, object.c_str(), name.c_str(), Type<T>::stored(), space.get(),
                                     H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT),
                   "cannot create attribute " + object + " " + name);
  if (H5Awrite(a.get(), Type<T>::memory(), &value) < 0) write_failed("cannot write attribute " + name);
}

bool has_attribute(hid_t file, const std::string& object, const std::string& name) {
  return exists(file, object) && H5Aexists_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

namespace {
Handle open_scalar_attribute(hid_t file, const std::string& object, const std::string& name) {
  const std::string where = "attribute '" + name + "' of '" + object + "'";
  if (!has_attribute(file, object, name)) throw LayoutError(where + " is missing");
  Handle a(H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT));
  Handle space(a.valid() ? H5Aget_space(a.get()) : -1);
  if (!space.valid() || H5Sget_simple_extent_npoints(space.get()) != 1)
    throw LayoutError(where + " is not a single value");
  return a;
}
}  // namespace

std::string read_string_attribute(hid_t file, const std::string& object, const std::string& name) {
  Handle a = open_scalar_attribute(file, object, name);
  const std::string where = "attribute '" + name + "' of '" + object + "'";
  Handle stored(H5Aget_type(a.get()));
  if (!stored.valid() || H5Tget_class(stored.get()) != H5T_STRING) throw LayoutError(where + " is not a string");
  // Refused unread: its bytes would come from the unchecksummed global heap.
  if (H5Tis_variable_str(stored.get()) != 0)
    throw LayoutError(where + " is a variable-length string (thom reads fixed-length strings only)");
  // Read the bytes, drop the terminator and any padding.
  const std::size_t n = H5Tget_size(stored.get());
  std::string s(n, '\0');
  if (n > 0 && H5Aread(a.get(), stored.get(), s.data()) < 0) throw LayoutError(where + " cannot be read");
  s.erase(std::find(s.begin(), s.end(), '\0'), s.end());
  return s;
}

bool is_variable_string_attribute(hid_t file, const std::string& object, const std::string& name) {
  Handle a = open_scalar_attribute(file, object, name);
  Handle stored(H5Aget_type(a.get()));
  return stored.valid() && H5Tget_class(stored.get()) == H5T_STRING && H5Tis_variable_str(stored.get()) > 0;
}

template <class T>
T read_attribute(hid_t file, const std::string& object, const std::string& name) {
  Handle a = open_scalar_attribute(file, object, name);
  Handle stored(H5Aget_type(a.get()));
  T v{};
  if (!stored.valid() || H5Tget_class(stored.get()) != Type<T>::kind || H5Aread(a.get(), Type<T>::memory(), &v) < 0)
    throw LayoutError("attribute '" + name + "' of '" + object + "' is not a number of the expected kind");
  return v;
}

#define THOM_H5_INSTANTIATE(T)                                                                    \
  template void write_table<T>(hid_t, const std::string&, const Table<T>&);                       \
  template Table<T> read_table<T>(hid_t, const std::string&, const std::vector<hsize_t>&);        \
  template void write_attribute<T>(hid_t, const std::string&, const std::string&, T);             \
  template T read_attribute<T>(hid_t, const std::string&, const std::string&);
THOM_H5_INSTANTIATE(double)
THOM_H5_INSTANTIATE(std::int8_t)
THOM_H5_INSTANTIATE(std::int32_t)
THOM_H5_INSTANTIATE(std::uint64_t)
#undef THOM_H5_INSTANTIATE

}  // namespace thom::h5
