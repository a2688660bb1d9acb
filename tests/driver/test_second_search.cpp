// [sweep] retry_precision: a leaf whose witnesses all finish without certifying it
// (unexplained) is searched a second time, finer; proved, its witnesses verify it. The
// settings of the second search; JobState searching again exactly the leaves a run
// without it leaves unexplained, and nothing else changed; witnesses turned verification
// designs; the same result whatever the order units complete in and across a resume
// taken while a second search is open.
#include <gtest/gtest.h>

#include <functional>
#include <set>
#include <sstream>

#include "drive.hpp"
#include "io/boundary_witness.hpp"
#include "mpi/driver/job_state.hpp"
#include "mpi/driver/summary.hpp"
#include "mpi/driver/verification.hpp"

using namespace thom;

namespace {

// d3 across the change of cusps of the chart at d2 = 1, r2 = 0.5, d4 = 0.35 (4 cusps to
// none), cusps only, cells refined once: at cusp precision 2e-2 some leaves next to the
// change are not proved though their witnesses agree (tests/integration/sweep_ranks_retry.cfg).
const std::string kSweep =
    "[manipulator]\nd2 = 1\nd4 = 0.35\nr2 = 0.5\n"
    "[search]\n"
    "theta2 = [-3.14159265358979324, 3.14159265358979324]\n"
    "theta3 = [-3.14159265358979324, 3.14159265358979324]\n"
    "cusp_precision = 2e-2\nnodes = no\n"
    "[sweep]\nd3 = [0.7, 1.7] / 5\nrefine_depth = 1\nverify = 2\nwitnesses = 2\n";
const std::string kRetry = "retry_precision = 2.5e-3\n";

JobConfig config(const std::string& extra = "") { return parse_config("retry.cfg", kSweep + extra); }

std::vector<const VerifyRecord*> records_of(const RunRecord& run, std::int32_t cell, CellRole role) {
  std::vector<const VerifyRecord*> out;
  for (const VerifyRecord& v : run.verified)
    if (v.cell == cell && v.role == role) out.push_back(&v);
  return out;
}

TEST(SecondSearch, SettingsOfALeafSearchedAgain) {
  const JobConfig c = config(kRetry + "cell_budget = 5000\nretry_budget = 70000\n");
  const SearchSettings first = cell_settings(c, CellRole::Sweep, 1), again = cell_settings(c, CellRole::Sweep, 1, true);
  EXPECT_EQ(first.cusp_precision, 2e-2);
  EXPECT_EQ(first.give_up_after_boxes, 5000u);
  EXPECT_EQ(again.cusp_precision, 2.5e-3);
  EXPECT_EQ(again.give_up_after_boxes, 70000u);
  EXPECT_TRUE(again.give_up_unproved);
  EXPECT_EQ(again.band(), first.band());
  // Without retry_budget the cell budget holds for the second search too.
  EXPECT_EQ(cell_settings(config(kRetry + "cell_budget = 5000\n"), CellRole::Sweep, 1, true).give_up_after_boxes, 5000u);
  // Witnesses and verification designs keep their own settings.
  EXPECT_EQ(cell_settings(c, CellRole::Witness, 1, false).cusp_precision, 1e-4);
}

TEST(SecondSearch, OnlyUnexplainedLeavesAreSearchedAgainAndProvedOnesAreVerifiedByTheirWitnesses) {
  const RunRecord plain = drive::finished(config());
  const RunRecord run = drive::finished(config(kRetry));
  ASSERT_EQ(run.cells.size(), plain.cells.size());  // the same tree: leaves are never refined

  std::set<std::int32_t> unexplained_before;
  for (const BoundaryRecord& b : certify_boundaries(plain))
    if (unexplained(b)) unexplained_before.insert(b.cell);
  ASSERT_GE(unexplained_before.size(), 2u);

  int proved_again = 0, boundary_again = 0;
  for (std::size_t i = 0; i < run.cells.size(); ++i) {
    const auto cell = static_cast<std::int32_t>(i);
    const CellState &s = run.cells[i], &before = plain.cells[i];
    EXPECT_EQ(s.retried, unexplained_before.count(cell) > 0) << "cell " << i;
    ASSERT_TRUE(s.complete);
    if (!s.retried) {  // untouched: status, counts, witnesses and verification designs
      EXPECT_EQ(s.status, before.status) << "cell " << i;
      EXPECT_EQ(s.report.cusps.size(), before.report.cusps.size()) << "cell " << i;
      EXPECT_EQ(records_of(run, cell, CellRole::Witness).size(), records_of(plain, cell, CellRole::Witness).size());
      EXPECT_EQ(records_of(run, cell, CellRole::Verification).size(),
                records_of(plain, cell, CellRole::Verification).size());
      continue;
    }
    const std::vector<const VerifyRecord*> before_witnesses = records_of(plain, cell, CellRole::Witness);
    ASSERT_EQ(before_witnesses.size(), 2u);
    if (s.status == CellStatus::Proved) {
      ++proved_again;
      // Its two witnesses are now its verification designs, agreeing with its count.
      EXPECT_TRUE(records_of(run, cell, CellRole::Witness).empty());
      const std::vector<const VerifyRecord*> verify = records_of(run, cell, CellRole::Verification);
      ASSERT_EQ(verify.size(), 2u);
      for (std::size_t k = 0; k < 2; ++k) {
        EXPECT_EQ(verify[k]->sample, before_witnesses[k]->sample);
        EXPECT_EQ(lo(verify[k]->design.d3), lo(before_witnesses[k]->design.d3));
        EXPECT_EQ(verify[k]->cusps, static_cast<std::int32_t>(s.report.cusps.size()));
        EXPECT_EQ(verify[k]->verdict, Verdict::Agrees);
      }
      EXPECT_GT(s.report.cusp_stats.boxes, 0u);
    } else {
      ++boundary_again;
      EXPECT_EQ(s.status, CellStatus::Boundary);
      EXPECT_EQ(records_of(run, cell, CellRole::Witness).size(), 2u);  // no new witnesses
    }
  }
  EXPECT_GE(proved_again, 1);
  EXPECT_GE(boundary_again, 1);

  std::ostringstream out;
  print_summary(out, run, "out.h5");
  EXPECT_NE(out.str().find("searched again: " + std::to_string(proved_again + boundary_again) +
                           " leaves their witnesses left unexplained, " + std::to_string(proved_again) +
                           " proved by the second search"),
            std::string::npos)
      << out.str();
  EXPECT_NE(out.str().find("0 disagreements"), std::string::npos) << out.str();
}

TEST(SecondSearch, SameResultWhateverTheOrderOfCompletion) {
  const JobConfig c = config(kRetry);
  drive::expect_same_results(drive::finished(c), drive::finished(c, {.reverse = true}));
}

// Runs unit by unit until `moment` holds for the snapshot, writes it to a file, resumes
// from the file and finishes: the same result as the run without a stop.
void expect_same_after_a_resume_at(const std::function<bool(const RunRecord&)>& moment, const std::string& what) {
  const JobConfig c = config(kRetry);
  const RunRecord whole = drive::finished(c);
  JobState job(c);
  RunRecord cut;
  bool found = false;
  while (!found && !job.finished()) {
    ASSERT_EQ(drive::run(job, {.stop_after = 1}), 1u);
    cut = job.snapshot("interrupted", 1.0, 1, Balance());
    found = moment(cut);
  }
  ASSERT_TRUE(found) << "no moment with " << what;
  drive::expect_same_results(whole, drive::finished_after_resume(c, cut));
}

TEST(SecondSearch, AnOpenSecondSearchSurvivesAResume) {
  expect_same_after_a_resume_at(
      [](const RunRecord& r) {
        for (const CellState& s : r.cells)
          if (s.retried && !s.complete) return true;
        return false;
      },
      "a second search open");
}

// A leaf with some witnesses finished and others open when the run stops: after the
// resume it is still searched again once all are in (the finished ones count).
TEST(SecondSearch, WitnessesFinishedBeforeAResumeCount) {
  expect_same_after_a_resume_at(
      [](const RunRecord& r) {
        std::set<std::int32_t> finished, open;
        for (const VerifyRecord& v : r.verified)
          if (v.role == CellRole::Witness) finished.insert(v.cell);
        for (const CellState& s : r.cells)
          if (s.role == CellRole::Witness && !s.complete) open.insert(s.verifies);
        for (const std::int32_t leaf : finished)
          if (open.count(leaf)) return true;
        return false;
      },
      "a leaf whose witnesses are partly finished");
}

}  // namespace
