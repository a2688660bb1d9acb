// check_writable: before a long run starts, make sure its result can be written where
// asked, without creating (for good) or touching anything.
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>

#include "io/result_file.hpp"

namespace thom {

std::string temporary_path(const std::string& path) { return path + ".tmp-" + std::to_string(::getpid()); }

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
    // A FIFO, a device (/dev/null): renaming the result over it would replace it.
    if (!S_ISREG(st.st_mode)) throw FileError(path + ": cannot write: not a regular file");
    if (::access(path.c_str(), W_OK) != 0)
      throw FileError(path + ": cannot write: " + std::strerror(errno));
  } else if (errno != ENOENT) {
    throw FileError(path + ": cannot write: " + std::strerror(errno));
  }
  // The temporary file itself: its name may be too long, its file system read-only or
  // not one that takes files (/proc), which nothing above shows.
  const std::string tmp = temporary_path(path);
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_EXCL, 0644);
  if (fd < 0) throw FileError(path + ": cannot write: temporary file " + tmp + ": " + std::strerror(errno));
  ::close(fd);
  ::unlink(tmp.c_str());
}

}  // namespace thom
