// The config a result file carries (root attribute `config`), read back for --resume and
// --merge: parsed under the result file's name, and checked against the record.
#pragma once

#include <string>

#include "io/job_config.hpp"
#include "io/run_record.hpp"

namespace thom {

/// Parses `run.config_text`. A mistake in it is reported as "FILE[config]:LINE: ..."
/// (FILE: the result file `file`, where the text is), not under the .cfg it once came
/// from. The record must be a run of that config: a single case's cell is the config's
/// manipulator, a sweep's cells lie in its ranges (other parameters exactly the
/// config's), the swept parameters and the grid counters fit it. Throws ConfigError
/// or FileError. The returned config keeps the original path (`run.config_path`).
JobConfig stored_config(const RunRecord& run, const std::string& file);

}  // namespace thom
