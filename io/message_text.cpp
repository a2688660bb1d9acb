#include "io/message_text.hpp"

namespace thom {
namespace {

void put_escaped(std::string& out, unsigned char c) {
  static const char* hex = "0123456789abcdef";
  out += "\\x";
  out += hex[c >> 4];
  out += hex[c & 15];
}

bool printable(unsigned char c) { return c >= 0x20 && c < 0x7f; }

std::string cut_note(std::size_t total) { return "...(" + std::to_string(total) + " bytes)"; }

}  // namespace

std::string excerpt(std::string_view s, std::size_t max) {
  std::string out;
  const std::size_t n = s.size() < max ? s.size() : max;
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (c == '\\') out += "\\\\";
    else if (printable(c)) out += static_cast<char>(c);
    else put_escaped(out, c);
  }
  if (s.size() > max) out += cut_note(s.size());
  return out;
}

std::string one_line(std::string_view s, std::size_t max) {
  std::string out;
  const std::size_t n = s.size() < max ? s.size() : max;
  for (std::size_t i = 0; i < n; ++i) {
    const auto c = static_cast<unsigned char>(s[i]);
    if (printable(c)) out += static_cast<char>(c);
    else put_escaped(out, c);
  }
  if (s.size() > max) out += cut_note(s.size());
  return out;
}

}  // namespace thom
