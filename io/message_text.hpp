// Text from the user (config lines, keys, values, file names) inside a one-line error
// message: never a raw control or non-ASCII byte on the terminal, never a megabyte line.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace thom {

/// `s` fit for quoting in a message: printable ASCII as is, a backslash as "\\", every
/// other byte (NUL, ESC, DEL, non-ASCII) as "\xNN"; cut after `max` bytes of `s` with
/// "...(N bytes)" so that the reader sees how much was left out.
std::string excerpt(std::string_view s, std::size_t max = 60);

/// A whole message on one line: bytes other than printable ASCII as "\xNN" (already
/// escaped text is left as it is), cut after `max` bytes.
std::string one_line(std::string_view s, std::size_t max = 2000);

}  // namespace thom
