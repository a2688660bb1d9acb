// The HDF5 result file (layout: io/FORMAT.md). Written to a temporary file beside the
// target and renamed over it, so the target is always a complete, readable file.
#pragma once

#include <stdexcept>
#include <string>

#include <vector>

#include "io/message_text.hpp"
#include "io/run_record.hpp"

namespace thom {

/// One line "FILE: what is wrong"; control and non-ASCII bytes (of a file name, say)
/// are escaped, an overlong message cut.
class FileError : public std::runtime_error {
 public:
  explicit FileError(const std::string& what) : std::runtime_error(one_line(what)) {}
};

/// Writes the whole record (atomically replacing `path`). Throws FileError.
void write_run_file(const std::string& path, const RunRecord& run);

/// Reads a file written by write_run_file (for --resume). Throws FileError with one
/// line naming the file and what is wrong (not HDF5, not a thom file, damaged, ...).
RunRecord read_run_file(const std::string& path);

/// Checks that `path` can be created or replaced, without touching an existing file: its
/// directory exists, an existing `path` is a regular file, and the temporary file that
/// write_run_file writes beside it can be created (it is created and removed again).
/// Throws FileError.
void check_writable(const std::string& path);

/// check_writable, and `path` is none of `inputs` (the same file under any name: the
/// config of the run, the slices of a merge). Throws FileError.
void check_output(const std::string& path, const std::vector<std::string>& inputs);

/// The temporary file write_run_file writes before renaming it over `path`.
std::string temporary_path(const std::string& path);

}  // namespace thom
