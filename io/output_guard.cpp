// check_output: the result file must never be one of the run's inputs.
#include <sys/stat.h>

#include <filesystem>

#include "io/result_file.hpp"

namespace thom {
namespace {

// Two names of one file (hard or symbolic links included), or one name spelled twice.
bool same_file(const std::string& a, const std::string& b) {
  struct stat sa {}, sb {};
  if (::stat(a.c_str(), &sa) == 0 && ::stat(b.c_str(), &sb) == 0)
    return sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
  std::error_code ec1, ec2;
  const auto pa = std::filesystem::weakly_canonical(a, ec1), pb = std::filesystem::weakly_canonical(b, ec2);
  return !ec1 && !ec2 && pa == pb;
}

}  // namespace

void check_output(const std::string& path, const std::vector<std::string>& inputs) {
  for (const std::string& input : inputs)
    if (same_file(path, input))
      throw FileError(path + ": is an input of this run (" + input + "); refusing to write the result over it");
  check_writable(path);
}

}  // namespace thom
