#include "io/h5_digest.hpp"

#include <algorithm>
#include <bit>
#include <map>
#include <vector>

#include "io/h5_table.hpp"
#include "io/sha256.hpp"

namespace thom::h5 {
namespace {

static_assert(std::endian::native == std::endian::little, "the digest hashes numbers as little-endian bytes");

// The memory type of a stored number type, and its tag ("f8", "i4", "u8", ...).
struct NumberType {
  hid_t memory = -1;
  std::string tag;
};

NumberType number_type(hid_t stored, const std::string& what) {
  const H5T_class_t c = H5Tget_class(stored);
  const std::size_t size = H5Tget_size(stored);
  if (c == H5T_FLOAT) {
    if (size == 4) return {H5T_NATIVE_FLOAT, "f4"};
    if (size == 8) return {H5T_NATIVE_DOUBLE, "f8"};
  } else if (c == H5T_INTEGER) {
    const bool sign = H5Tget_sign(stored) == H5T_SGN_2;
    const hid_t types[2][4] = {{H5T_NATIVE_UINT8, H5T_NATIVE_UINT16, H5T_NATIVE_UINT32, H5T_NATIVE_UINT64},
                               {H5T_NATIVE_INT8, H5T_NATIVE_INT16, H5T_NATIVE_INT32, H5T_NATIVE_INT64}};
    const int k = size == 1 ? 0 : size == 2 ? 1 : size == 4 ? 2 : size == 8 ? 3 : -1;
    if (k >= 0) return {types[sign][k], (sign ? "i" : "u") + std::to_string(size)};
  }
  throw LayoutError(what + " holds data of a kind thom never writes");
}

std::string shape_of(hid_t space) {
  const int rank = H5Sget_simple_extent_ndims(space);
  if (rank < 0) return "?";
  std::vector<hsize_t> dims(rank);
  if (rank > 0) H5Sget_simple_extent_dims(space, dims.data(), nullptr);
  std::string s;
  for (int i = 0; i < rank; ++i) s += (i ? "," : "") + std::to_string(dims[i]);
  return s;
}

// One entry: "type NUL shape NUL" then the SHA-256 of the data bytes.
std::string entry(const std::string& tag, const std::string& shape, const void* data, std::size_t n) {
  Sha256 h;
  h.update(data, n);
  const auto d = h.finish();
  return tag + '\0' + shape + '\0' + std::string(d.begin(), d.end());
}

class Walker {
 public:
  explicit Walker(hid_t file) : file_(file) {}

  void group(const std::string& path) {
    Handle g(H5Gopen2(file_, path.c_str(), H5P_DEFAULT));
    if (!g.valid()) throw LayoutError("'" + path + "' cannot be opened (" + last_error() + ")");
    attributes(g.get(), path);
    // In native order: HDF5 then walks the name index itself. Sorted by name (H5_ITER_INC),
    // HDF5 1.10 builds a table of the links first, and on a damaged file frees pointers of
    // that table it never set (HDFGroup/hdf5#5375, fixed after Debian 12's 1.10.8). The
    // digest does not depend on the order (entries_ is sorted); the names are sorted so
    // that the first error reported does not either.
    H5G_info_t info{};
    if (H5Gget_info(g.get(), &info) < 0) throw LayoutError("'" + path + "' cannot be read");
    std::vector<std::string> names;
    hsize_t idx = 0;
    if (H5Literate(g.get(), H5_INDEX_NAME, H5_ITER_NATIVE, &idx, collect_name<H5L_info_t>, &names) < 0 ||
        names.size() != info.nlinks)
      throw LayoutError("a link of '" + path + "' cannot be read");
    std::sort(names.begin(), names.end());
    for (const std::string& name : names) {
      const std::string child = (path == "/" ? "/" : path + "/") + name;
      H5L_info_t link{};
      if (H5Lget_info(g.get(), name.c_str(), &link, H5P_DEFAULT) < 0 || link.type != H5L_TYPE_HARD)
        throw LayoutError("'" + child + "' is a link of a kind thom never writes");
      Handle o(H5Oopen(g.get(), name.c_str(), H5P_DEFAULT));
      if (!o.valid()) throw LayoutError("'" + child + "' cannot be opened (" + last_error() + ")");
      const H5I_type_t t = H5Iget_type(o.get());
      if (t == H5I_GROUP) {
        o.reset();
        group(child);
      } else if (t == H5I_DATASET) {
        dataset(o.get(), child);
        attributes(o.get(), child);
      } else {
        throw LayoutError("'" + child + "' is an object of a kind thom never writes");
      }
    }
  }

  std::string digest() const {
    Sha256 h;
    for (const auto& [key, value] : entries_) {
      h.update(key);
      h.update("\0", 1);
      h.update(value);
    }
    return "sha256:" + Sha256::hex(h.finish());
  }

 private:
  void dataset(hid_t d, const std::string& path) {
    Handle stored(H5Dget_type(d));
    Handle space(H5Dget_space(d));
    if (!stored.valid() || !space.valid()) throw LayoutError("dataset '" + path + "' cannot be read");
    const NumberType type = number_type(stored.get(), "dataset '" + path + "'");
    const hssize_t points = H5Sget_simple_extent_npoints(space.get());
    std::vector<unsigned char> data(static_cast<std::size_t>(points) * H5Tget_size(type.memory));
    if (!data.empty() && H5Dread(d, type.memory, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
      throw LayoutError("dataset '" + path + "' cannot be read (" + last_error() + ")");
    entries_[path] = entry(type.tag, shape_of(space.get()), data.data(), data.size());
  }

  // The callback of H5Literate (Info = H5L_info_t) and H5Aiterate2 (H5A_info_t).
  template <class Info>
  static herr_t collect_name(hid_t, const char* name, const Info*, void* out) {
    static_cast<std::vector<std::string>*>(out)->push_back(name);
    return 0;
  }

  void attributes(hid_t object, const std::string& path) {
    std::vector<std::string> names;
    hsize_t idx = 0;
    // Native order, as for links (dense attribute storage has the same table).
    if (H5Aiterate2(object, H5_INDEX_NAME, H5_ITER_NATIVE, &idx, collect_name<H5A_info_t>, &names) < 0)
      throw LayoutError("the attributes of '" + path + "' cannot be read");
    std::sort(names.begin(), names.end());
    for (const std::string& name : names) {
      if (path == "/" && name == kDigestAttribute) continue;
      const std::string key = path + "@" + name, what = "attribute '" + name + "' of '" + path + "'";
      Handle a(H5Aopen(object, name.c_str(), H5P_DEFAULT));
      Handle stored(a.valid() ? H5Aget_type(a.get()) : -1);
      Handle space(a.valid() ? H5Aget_space(a.get()) : -1);
      if (!stored.valid() || !space.valid()) throw LayoutError(what + " cannot be read");
      if (H5Tget_class(stored.get()) == H5T_STRING) {
        const std::string s = read_string_attribute(file_, path, name);
        entries_[key] = entry("s", shape_of(space.get()), s.data(), s.size());
        continue;
      }
      const NumberType type = number_type(stored.get(), what);
      const hssize_t points = H5Sget_simple_extent_npoints(space.get());
      std::vector<unsigned char> data(static_cast<std::size_t>(points) * H5Tget_size(type.memory));
      if (!data.empty() && H5Aread(a.get(), type.memory, data.data()) < 0) throw LayoutError(what + " cannot be read");
      entries_[key] = entry(type.tag, shape_of(space.get()), data.data(), data.size());
    }
  }

  hid_t file_;
  std::map<std::string, std::string> entries_;  // name -> entry, in name order
};

}  // namespace

std::string content_digest(hid_t file) {
  Walker w(file);
  w.group("/");
  return w.digest();
}

}  // namespace thom::h5
