// The invariant checker itself must catch what it is there to catch.

#include "swarmbuild/experiments/invariants.hpp"

#include <gtest/gtest.h>

#include "support/test_support.hpp"
#include "swarmbuild/io/shape_file.hpp"

namespace swarmbuild {
namespace {

using lattice::Axis;
using lattice::Cell;

world::Scenario u_target() {
  world::Params p;
  return sim::shape_scenario(io::parse_text_grid("#..#\nM###\n", "u").shape, p);
}

TEST(Invariants, AGapInARowSegmentIsFound) {
  world::Params p;
  const world::Scenario sc = sim::square_scenario(5, p);
  world::World w = testing::bare_world(sc);
  w.add_block(Cell{2, 0});
  EXPECT_FALSE(experiments::segment_contiguous(sc, w, Cell{0, 0}, Axis::row));
  EXPECT_TRUE(experiments::segment_contiguous(sc, w, Cell{0, 0}, Axis::column));
  const auto v = experiments::check_invariants(sc, w);
  ASSERT_FALSE(v.empty());
  EXPECT_NE(v.front().find("gap"), std::string::npos);
}

TEST(Invariants, BlocksInDifferentSegmentsOfOneRowAreNotAGap) {
  const world::Scenario sc = u_target();
  world::World w = testing::bare_world(sc);
  for (const Cell c : {Cell{1, 0}, Cell{2, 0}, Cell{3, 0}, Cell{0, 1}, Cell{3, 1}}) w.add_block(c);
  EXPECT_TRUE(experiments::check_invariants(sc, w).empty());
}

TEST(Invariants, ABlockOutsideTheTargetAndADisconnectedBlockAreFound) {
  const world::Scenario sc = u_target();
  world::World w = testing::bare_world(sc);
  w.add_block(Cell{1, 1});  // outside the target
  w.add_block(Cell{3, 1});  // not connected to the marker
  const auto v = experiments::check_invariants(sc, w);
  bool outside = false;
  bool disconnected = false;
  for (const auto& s : v) {
    outside = outside || s.find("outside the target") != std::string::npos;
    disconnected = disconnected || s.find("not connected") != std::string::npos;
  }
  EXPECT_TRUE(outside);
  EXPECT_TRUE(disconnected);
}

}  // namespace
}  // namespace swarmbuild
