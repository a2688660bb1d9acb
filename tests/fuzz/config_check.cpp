// The checks thom_mpi makes before a run (thom_mpi CONFIG -o OUTPUT: load_config, then
// check_output), for many configs in one process, so that the fuzzer can try thousands
// of them in seconds. Reads lines "CONFIG<TAB>OUTPUT" from stdin and writes, for each,
// "ok\n" or "refused N\n" followed by the N bytes of the one-line message and "\n";
// anything else thrown is "crash N\n..." (a bug the fuzzer reports).
#include <iostream>
#include <string>

#include "io/job_config.hpp"
#include "io/result_file.hpp"

namespace {

void record(const char* kind, const std::string& message) {
  std::cout << kind << " " << message.size() << "\n" << message << "\n";
}

}  // namespace

int main() {
  std::string line;
  while (std::getline(std::cin, line)) {
    const std::size_t tab = line.find('\t');
    const std::string config = line.substr(0, tab), output = tab == std::string::npos ? "" : line.substr(tab + 1);
    try {
      const thom::JobConfig c = thom::load_config(config);
      thom::check_output(output, {config});
      std::cout << "ok\n";
    } catch (const thom::ConfigError& e) {
      record("refused", e.what());
    } catch (const thom::FileError& e) {
      record("refused", e.what());
    } catch (const std::exception& e) {
      record("crash", std::string("unexpected exception: ") + e.what());
    }
    std::cout.flush();
  }
  return 0;
}
