// Per-step data (experiments/series.hpp) and the run loop stepped in pieces (RunLoop).

#include <gtest/gtest.h>

#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/experiments/run.hpp"
#include "swarmbuild/experiments/series.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"

namespace {

using namespace swarmbuild;

world::Scenario square(int n, int robots, const char* algorithm = "communicative") {
  world::Params p;
  p.robots = robots;
  p.seed = 5;
  p.algorithm = algorithm;
  return sim::square_scenario(n, p);
}

TEST(RunLoop, SteppedInPiecesGivesTheSameSummaryAsRun) {
  const world::Scenario sc = square(9, 6);
  world::World a = sim::make_world(sc);
  const experiments::Summary whole = experiments::run(sc, a);
  world::World b = sim::make_world(sc);
  experiments::RunLoop loop(sc, b);
  int calls = 0;
  while (!loop.advance(7)) ++calls;
  const experiments::Summary pieces = loop.summary();
  EXPECT_GT(calls, 10);
  EXPECT_TRUE(pieces.completed);
  EXPECT_EQ(experiments::result_csv(pieces), experiments::result_csv(whole));
  EXPECT_EQ(b.step, a.step);
  // nothing more happens once it has ended
  EXPECT_TRUE(loop.advance(100));
  EXPECT_EQ(b.step, a.step);
}

TEST(RunLoop, TheSummarySoFarCountsWhatHappenedSoFar) {
  const world::Scenario sc = square(9, 6);
  world::World w = sim::make_world(sc);
  experiments::RunLoop loop(sc, w);
  EXPECT_FALSE(loop.advance(50));
  const experiments::Summary s = loop.summary();
  EXPECT_EQ(s.steps, 50);
  EXPECT_FALSE(s.completed);
  EXPECT_EQ(s.structure_blocks, static_cast<std::int64_t>(w.block_count()));
}

TEST(SeriesRecorder, SamplesStepZeroEveryKStepsAndTheLastStep) {
  const world::Scenario sc = square(9, 6);
  world::World w = sim::make_world(sc);
  experiments::SeriesRecorder series(10);
  sim::Observer* observers[] = {&series};
  const experiments::Summary s = experiments::run(sc, w, observers);
  ASSERT_TRUE(s.completed);
  const auto& rows = series.rows();
  ASSERT_GE(rows.size(), 3U);
  EXPECT_EQ(rows.front().step, 0);
  EXPECT_EQ(rows.front().blocks, 1);
  for (std::size_t i = 1; i + 1 < rows.size(); ++i) EXPECT_EQ(rows[i].step, static_cast<std::int64_t>(10 * i));
  EXPECT_EQ(rows.back().step, s.steps);
  EXPECT_EQ(rows.back().blocks, s.structure_blocks);
  EXPECT_EQ(rows.back().give_ups, s.give_ups);
  // a completed run's robots are idle: none carries or waits
  EXPECT_EQ(rows.back().robots_carrying, 0);
  EXPECT_EQ(rows.back().robots_waiting, 0);
  // blocks only grow while building, and some robot carried a block along the way
  std::int64_t carried = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_GE(rows[i].blocks, rows[i - 1].blocks);
    carried += rows[i].robots_carrying;
  }
  EXPECT_GT(carried, 0);
}

TEST(SeriesRecorder, SitesAreTheAlgorithmsSitesAndMessagesTheQueue) {
  const world::Scenario sc = square(11, 20);
  world::World w = sim::make_world(sc);
  experiments::SeriesRecorder series(1);
  sim::Observer* observers[] = {&series};
  experiments::RunLoop loop(sc, w, observers);
  for (int i = 0; i < 60 && !loop.ended(); ++i) {
    (void)loop.advance(1);
    const experiments::SeriesRow& row = series.rows().back();
    ASSERT_EQ(row.step, w.step);
    EXPECT_EQ(row.sites, static_cast<std::int64_t>(algorithms::algorithm_named("communicative").sites(sc, w).size()));
    EXPECT_EQ(row.messages_in_flight, static_cast<std::int64_t>(w.messages.size() + w.immediate.size()));
    EXPECT_EQ(row.blocks, static_cast<std::int64_t>(w.block_count()));
  }
}

TEST(SeriesRecorder, CountsARobotBlockedByAnotherAsWaiting) {
  // many robots on a small square crowd its perimeter: some stand still while on their way
  const world::Scenario sc = square(7, 60);
  world::World w = sim::make_world(sc);
  experiments::SeriesRecorder series(1);
  sim::Observer* observers[] = {&series};
  (void)experiments::run(sc, w, observers);
  std::int64_t waiting = 0;
  for (const experiments::SeriesRow& row : series.rows()) waiting += row.robots_waiting;
  EXPECT_GT(waiting, 0);
}

TEST(SeriesCsv, WritesTheHeaderAndPicksColumns) {
  std::vector<experiments::SeriesRow> rows(1);
  rows[0].step = 4;
  rows[0].blocks = 3;
  rows[0].give_ups = 2;
  EXPECT_EQ(experiments::series_csv(rows),
            "step,blocks,sites,robots_carrying,robots_waiting,messages_in_flight,give_ups\n4,3,0,0,0,0,2\n");
  const std::string_view some[] = {"give_ups", "step"};
  EXPECT_EQ(experiments::series_csv(rows, some), "step,give_ups\n4,2\n");
}

}  // namespace
