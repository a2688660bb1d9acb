// Issue 13, item 2: the set-up of a job (queuing sweep cells, finding internal-motion
// lines) is bounded in time and memory and stops when a signal asks, and a checkpoint
// taken at any moment of it resumes to the uninterrupted result.
#include <gtest/gtest.h>

#include <chrono>

#include "mpi/driver/job_state.hpp"
#include "search/cancel.hpp"
#include "search/internal_motion.hpp"
#include "search/sweep.hpp"

using namespace thom;

namespace {

struct NoCancel {  // every test leaves the flag as it found it
  ~NoCancel() { request_cancel(0); }
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

const std::string kBase =
    "[manipulator]\nd2 = 1\nd3 = 1.5\nd4 = 0.7\nr2 = 0.5\n[search]\nnodes = no\ncusp_precision = 1e-2\n";

TEST(SweepCells, EachCellFromItsIndexIsTheGridsCell) {
  const JobConfig c = parse_config("g.cfg", kBase + "[sweep]\nd3 = [0.5, 3] / 7\nd4 = [0.2, 2] / 3\nr3 = [0, 1] / 2\n");
  const std::vector<Parameters> grid = sweep_grid(c.manipulator, c.sweep);
  ASSERT_EQ(sweep_cell_count(c.sweep), grid.size());
  for (std::size_t k = 0; k < grid.size(); ++k) {
    const Parameters p = sweep_cell(c.manipulator, c.sweep, k);
    for (int i = 0; i < 7; ++i) {
      EXPECT_EQ(lo(p[i]), lo(grid[k][i])) << k;
      EXPECT_EQ(hi(p[i]), hi(grid[k][i])) << k;
    }
  }
}

// Before: the constructor built all 1.6e9 cells (6 GB after 20 s) and ignored SIGTERM.
TEST(LazyGrid, AHugeSweepStartsAtOnceAndHoldsFewCells) {
  const JobConfig c = parse_config("h.cfg", kBase + "[sweep]\nd3 = [0.5, 3] / 40000\nd4 = [0.2, 2] / 40000\n");
  const auto t0 = std::chrono::steady_clock::now();
  JobState job(c);
  ASSERT_TRUE(job.has_work());
  const Unit first = job.take();  // a sweep's cells go out whole, made as they are taken
  EXPECT_EQ(first.kind, Unit::Kind::Cell);
  EXPECT_LT(seconds_since(t0), 5.0);
  const RunRecord r = job.snapshot("interrupted", 0.0, 1, Balance());
  EXPECT_EQ(r.cells.size(), 1u);
  EXPECT_EQ(r.grid_end, 1'600'000'000u);
  EXPECT_EQ(r.grid_next, r.cells.size());
  EXPECT_EQ(job.progress().cells, 1'600'000'000u);
  // A slice knows its own range.
  JobState slice(c, {3, 4});
  ASSERT_TRUE(slice.has_work());
  slice.take();
  const RunRecord s = slice.snapshot("interrupted", 0.0, 1, Balance());
  EXPECT_EQ(s.grid_end, 1'600'000'000u);
  EXPECT_EQ(s.grid_next, 1'200'000'000u + s.cells.size());
}

TEST(LazyGrid, QueuingStopsWhenASignalAsks) {
  NoCancel restore;
  // Making a grid cell as it is taken looks at the signal first.
  JobConfig c = parse_config("h.cfg", kBase + "[sweep]\nd3 = [0.5, 3] / 40000\nd4 = [0.2, 2] / 40000\n");
  JobState job(c);
  request_cancel(15);
  try {
    job.take();
    ADD_FAILURE() << "not cancelled";
  } catch (const Cancelled& e) {
    EXPECT_EQ(e.signal, 15);
  }
}

Parameters case_f_with_d4(const Interval& d4) {
  Parameters p;
  p.d2 = Interval(1.0), p.d3 = Interval(0.5), p.d4 = d4, p.r2 = Interval(0.2);
  return p;
}

// Before: d4 = [-1, 1] (p_x' = -d4 sin θ3 always contains 0) split θ3 down to 1e-12
// everywhere (4.3 GB, SIGTERM ignored). The config refuses such a box now; the search
// itself stays bounded for any box, reporting what it did not examine as set aside.
TEST(InternalMotion, AnyParameterBoxEndsQuicklyAndSoundly) {
  for (const Interval& d4 : {Interval(-1.0, 1.0), Interval(-1e300, 1e300), Interval(1e-300, 1e6)}) {
    const KinematicMap map(case_f_with_d4(d4));
    const auto t0 = std::chrono::steady_clock::now();
    const InternalMotion im = find_internal_motion(map, Interval(-3.1415, 3.1415), 1e-3);
    EXPECT_LT(seconds_since(t0), 10.0);
    ASSERT_FALSE(im.lines.empty());
    // d4 = 1.3 of case f (two lines θ3 = ±acos(-0.5/1.3)) lies in the first two boxes:
    // every line of it must be inside a band that is set aside or searched through.
    EXPECT_EQ(im.lines.size(), im.bands.size());
  }
  const InternalMotion wide = find_internal_motion(KinematicMap(case_f_with_d4(Interval(-1.0, 1.0))),
                                                   Interval(-3.1415, 3.1415), 1e-3);
  EXPECT_TRUE(wide.set_aside);  // not examined to the end: reported undecided
  // A point manipulator is untouched by the bound: case f's two lines, searched through.
  const InternalMotion f = find_internal_motion(KinematicMap(case_f_with_d4(Interval(1.3))),
                                                Interval(-3.1415, 3.1415), 1e-3);
  EXPECT_EQ(f.lines.size(), 2u);
  EXPECT_FALSE(f.set_aside);
}

TEST(InternalMotion, StopsWhenASignalAsks) {
  NoCancel restore;
  const KinematicMap map(case_f_with_d4(Interval(-1.0, 1.0)));
  request_cancel(2);
  EXPECT_THROW(find_internal_motion(map, Interval(-3.1415, 3.1415), 1e-3), Cancelled);
}

// A cell whose items were all done when its finishing was cut short (a checkpoint then
// holds it open, without items): resumed, it is finished, not searched a second time.
TEST(Resume, ACellCutShortWhileFinishingIsFinishedNotSearchedAgain) {
  const JobConfig c = parse_config("e.cfg", kBase);
  JobState whole(c);
  std::vector<WorkItem> items;
  while (whole.has_work()) items.push_back(whole.take().item);
  ASSERT_GT(items.size(), 1u);
  RunRecord cut = whole.snapshot("interrupted", 0.0, 1, Balance());  // every item running
  for (const WorkItem& w : items) whole.complete(w.id, whole.analysis(w.cell).run(w));
  ASSERT_TRUE(whole.finished());
  const RunRecord done = whole.snapshot("complete", 0.0, 1, Balance());

  // The checkpoint of the moment after the last result, before the cell was finished.
  for (const WorkItem& w : cut.outstanding) {
    JobState scratch(c);
    cut.cells[0].collected.add(scratch.analysis(0).run(w));
  }
  cut.outstanding.clear();
  JobState resumed(c, cut);
  EXPECT_TRUE(resumed.finished());
  const RunRecord end = resumed.snapshot("complete", 0.0, 1, Balance());
  ASSERT_EQ(end.cells.size(), 1u);
  EXPECT_TRUE(end.cells[0].complete);
  EXPECT_EQ(end.cells[0].report.cusps.size(), done.cells[0].report.cusps.size());
  EXPECT_EQ(end.cells[0].report.cusp_stats.boxes, done.cells[0].report.cusp_stats.boxes);
  EXPECT_EQ(end.next_item_id, done.next_item_id);  // no item made again
}

}  // namespace
