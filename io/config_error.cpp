#include "io/job_config.hpp"
#include "io/message_text.hpp"

namespace thom {
namespace {

// "FILE:LINE: key 'KEY': MESSAGE"; the key part is left out when no key is at fault
// (an unreadable file), so the line never reads "key ''". Whatever came from the file
// (the key, values quoted in the message) is escaped and cut: one short printable line.
std::string config_message(const std::string& file, int line, const std::string& key,
                           const std::string& message) {
  std::string s = one_line(file, 500) + ":" + std::to_string(line) + ": ";
  if (!key.empty()) s += "key '" + excerpt(key, 60) + "': ";
  return s + one_line(message, 500);
}

}  // namespace

ConfigError::ConfigError(const std::string& file, int line, const std::string& key,
                         const std::string& message)
    : std::runtime_error(config_message(file, line, key, message)),
      file_(file),
      line_(line),
      key_(key) {}

}  // namespace thom
