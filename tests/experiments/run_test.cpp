// experiments::run: stop conditions are observers too, and the summary's results come from one
// table (the JSON keys, the sweep's CSV columns).

#include <gtest/gtest.h>

#include "support/test_support.hpp"
#include "swarmbuild/experiments/run.hpp"
#include "swarmbuild/io/summary_json.hpp"

namespace swarmbuild::experiments {
namespace {

/// Ends the run once `at` steps are done.
class StopAt final : public sim::Observer {
 public:
  explicit StopAt(std::int64_t at) : at_(at) {}
  std::string stop_reason(const world::Scenario& /*sc*/, const world::World& w) override {
    return w.step >= at_ ? "enough after " + std::to_string(at_) + " steps" : std::string();
  }

 private:
  std::int64_t at_;
};

TEST(Run, AnObserverCanEndTheRunAndTheSummarySaysWhy) {
  world::Params p;
  p.robots = 10;
  const world::Scenario sc = sim::square_scenario(21, p);
  world::World w = sim::make_world(sc);
  StopAt stop(30);
  sim::Observer* obs[] = {&stop};
  const Summary s = run(sc, w, obs);
  EXPECT_EQ(s.steps, 30);
  EXPECT_FALSE(s.completed);
  EXPECT_FALSE(s.stuck);
  EXPECT_EQ(s.stop_reason, "enough after 30 steps");
  const auto j = io::summary_to_json(s, "square 21");
  EXPECT_EQ(j["stop_reason"], "enough after 30 steps");
  // without it the same run goes on to completion
  world::World w2 = sim::make_world(sc);
  const Summary full = run(sc, w2);
  EXPECT_TRUE(full.completed);
  EXPECT_TRUE(full.stop_reason.empty());
  EXPECT_FALSE(io::summary_to_json(full, "square 21").contains("stop_reason"));
}

TEST(Run, ResultsAreOneTableForJsonAndCsv) {
  world::Params p;
  p.robots = 3;
  const world::Scenario sc = sim::square_scenario(5, p);
  world::World w = sim::make_world(sc);
  const Summary s = run(sc, w);
  const auto j = io::summary_to_json(s, "square 5");
  const std::string header = result_csv_header();
  const std::string row = result_csv(s);
  EXPECT_EQ(std::count(header.begin(), header.end(), ','), std::count(row.begin(), row.end(), ','));
  for (const ResultInfo& r : result_table()) {
    EXPECT_TRUE(j.contains(std::string(r.name))) << r.name;
    EXPECT_NE(header.find(std::string(r.name)), std::string::npos) << r.name;
  }
  EXPECT_EQ(header.rfind("completed,stuck,steps,structure_blocks,target_blocks,", 0), 0U) << header;
  EXPECT_EQ(row.rfind("1,0,", 0), 0U) << row;
  EXPECT_EQ(s.robot_steps, w.counters.robot_steps);
}

}  // namespace
}  // namespace swarmbuild::experiments
