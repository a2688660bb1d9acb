#include "case_runs.hpp"

namespace collision_test {

std::unique_ptr<CaseRun> run_case(const std::string& path, double precision, int method) {
  auto run = std::make_unique<CaseRun>();
  run->config = thom::load_config(path);
  if (precision > 0.0 || method >= 0) {
    auto spec = std::make_shared<thom::CollisionSpec>(*run->config.search.collision);
    if (precision > 0.0) spec->precision = precision;
    if (method >= 0) spec->method = static_cast<thom::PairMethod>(method);
    run->config.search.collision = spec;
  }
  run->analysis = std::make_unique<thom::CaseAnalysis>(run->config.manipulator, run->config.search);
  std::uint64_t id = 0;
  thom::CaseCollector cases;
  thom::CollisionCollector paving;
  for (const thom::WorkItem& w : run->analysis->initial_items(0, id)) {
    const thom::ItemResult r = run->analysis->run(w);
    if (r.kind == thom::SearchKind::Collision) paving.add(r);
    else cases.add(r);
  }
  run->cases = cases.resolve(*run->analysis);
  run->collision = thom::resolve_collision(*run->analysis->collision(), paving, run->cases);
  return run;
}

}  // namespace collision_test
