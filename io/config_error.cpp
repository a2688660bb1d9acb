#include "io/job_config.hpp"

namespace thom {
namespace {

// "FILE:LINE: key 'KEY': MESSAGE"; the key part is left out when no key is at fault
// (an unreadable file), so the line never reads "key ''".
std::string config_message(const std::string& file, int line, const std::string& key,
                           const std::string& message) {
  std::string s = file + ":" + std::to_string(line) + ": ";
  if (!key.empty()) s += "key '" + key + "': ";
  return s + message;
}

}  // namespace

ConfigError::ConfigError(const std::string& file, int line, const std::string& key,
                         const std::string& message)
    : std::runtime_error(config_message(file, line, key, message)),
      file_(file),
      line_(line),
      key_(key) {}

}  // namespace thom
