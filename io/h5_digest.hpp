// The digest of a result file's content (io/FORMAT.md, "Digest"): SHA-256 over every
// dataset and every attribute but the root's `digest` itself, in name order. thom writes
// it last into every file; --resume, --merge and thom_report recompute it and refuse a
// file whose content is not what thom wrote (an edit, or damage that the checksums of
// HDF5 did not catch). Reading every dataset also makes HDF5 check every chunk's
// Fletcher-32 checksum.
#pragma once

#include <string>

#include "io/h5_handle.hpp"

namespace thom::h5 {

inline constexpr const char* kDigestAttribute = "digest";

/// "sha256:<64 hex digits>" of the open file's content. Throws LayoutError when an
/// object cannot be read (a damaged chunk) or is of a kind thom never writes.
std::string content_digest(hid_t file);

}  // namespace thom::h5
