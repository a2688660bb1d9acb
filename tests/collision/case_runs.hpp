// A collision job run serially in the test (no MPI, no HDF5): every work item of the case,
// then the case's resolution and the collision analysis, as JobState does.
#pragma once

#include <memory>
#include <string>

#include "collision/collision_report.hpp"
#include "io/job_config.hpp"
#include "search/case_analysis.hpp"

namespace collision_test {

struct CaseRun {
  thom::JobConfig config;
  std::unique_ptr<thom::CaseAnalysis> analysis;
  thom::CaseReport cases;
  thom::CollisionReport collision;
  const thom::CollisionSpec& spec() const { return *config.search.collision; }
};

/// jobs/cases/NAME.cfg; `precision` > 0 overrides [collision] precision, `method` the pair test.
std::unique_ptr<CaseRun> run_case(const std::string& path, double precision = 0.0, int method = -1);

}  // namespace collision_test
