// check_writable: before a long run starts, make sure its result can be written where
// asked, without creating or touching anything.
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "io/result_file.hpp"

namespace thom {

void check_writable(const std::string& path) {
  if (path.empty()) throw FileError("(empty path): no result file name given");
  const std::size_t slash = path.rfind('/');
  const std::string dir = slash == std::string::npos ? "." : slash == 0 ? "/" : path.substr(0, slash);
  if (slash == path.size() - 1) throw FileError(path + ": names a directory, not a file");
  struct stat st {};
  if (::stat(dir.c_str(), &st) != 0)
    throw FileError(path + ": cannot write: directory " + dir + ": " + std::strerror(errno));
  if (!S_ISDIR(st.st_mode)) throw FileError(path + ": cannot write: " + dir + " is not a directory");
  // The file is written beside the target and renamed over it: the directory must
  // accept new entries.
  if (::access(dir.c_str(), W_OK | X_OK) != 0)
    throw FileError(path + ": cannot write: directory " + dir + ": " + std::strerror(errno));
  if (::stat(path.c_str(), &st) == 0) {
    if (S_ISDIR(st.st_mode)) throw FileError(path + ": is a directory");
    if (::access(path.c_str(), W_OK) != 0)
      throw FileError(path + ": cannot write: " + std::strerror(errno));
  }
}

}  // namespace thom
