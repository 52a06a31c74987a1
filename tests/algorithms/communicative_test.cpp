// Algorithm 2's block protocol, message by message (§5.1, Fig. 6), the row consultation, and
// the segment scoping that makes it correct on compound shapes (§5.2).

#include "swarmbuild/algorithms/communicative.hpp"

#include <gtest/gtest.h>

#include "support/test_support.hpp"
#include "swarmbuild/io/shape_file.hpp"

namespace swarmbuild {
namespace {

using algorithms::communicative::Answer;
using lattice::Cell;
using lattice::Dir;
using testing::side;
using world::SideState;
namespace comm = algorithms::communicative;

world::Scenario unbounded(int delay) {
  world::Params p;
  p.message_delay = delay;
  return sim::unbounded_scenario(1000, p);
}

/// Fig. 6A: a lower row of four blocks (x = 0..3, y = 0) under an upper row.
world::World fig6_structure(const world::Scenario& sc) {
  world::World w = testing::bare_world(sc);
  for (int x = 1; x <= 3; ++x) testing::place(sc, w, Cell{x, 0});
  for (int x = 0; x <= 3; ++x) testing::place(sc, w, Cell{x, 1});
  testing::deliver_until_idle(sc, w);
  return w;
}

TEST(AlgorithmTwoF, MapsDoneToCornerOpenToOpenAndTheRestToClosed) {
  EXPECT_EQ(comm::f(SideState::done), SideState::corner);
  EXPECT_EQ(comm::f(SideState::open), SideState::open);
  EXPECT_EQ(comm::f(SideState::closed), SideState::closed);
  EXPECT_EQ(comm::f(SideState::corner), SideState::closed);
}

TEST(Figure6, SouthSidesOfTheLowerRowAreOpenBeforeAnyBlockInTheRowBelow) {
  const world::Scenario sc = unbounded(1);
  const world::World w = fig6_structure(sc);
  for (int x = 0; x <= 3; ++x) EXPECT_EQ(side(w, Cell{x, 0}, Dir::south), SideState::open) << x;
  // sides touching other blocks are done
  EXPECT_EQ(side(w, Cell{1, 0}, Dir::west), SideState::done);
  EXPECT_EQ(side(w, Cell{1, 0}, Dir::north), SideState::done);
}

TEST(Figure6, AttachingBelowTheRowMarksDoneCornerAndClosedMessageByMessage) {
  const world::Scenario sc = unbounded(1);
  world::World w = fig6_structure(sc);
  const world::BlockId east_end = w.block_at(Cell{3, 0});
  // a robot at (3, -1) asks the east end: open, so the row is consulted first
  EXPECT_EQ(comm::answer(sc, w, east_end, Dir::south), Answer::wait);
  EXPECT_EQ(w.messages.size(), 1U);
  // the consultation walks west one hop a step to the end of the row, and back
  const SideState before = side(w, Cell{0, 0}, Dir::south);
  EXPECT_EQ(before, SideState::open);
  int steps = 0;
  while (comm::peek(sc, w, east_end, Dir::south) == Answer::wait) {
    ASSERT_EQ(testing::deliver_one_step(sc, w), 1) << "one message in flight at a time along a row";
    ++steps;
  }
  EXPECT_EQ(steps, 6) << "three hops out and three back";
  EXPECT_EQ(comm::answer(sc, w, east_end, Dir::south), Answer::yes);
  // the grant sends close(S) west: it reaches (2,0) after one step, (0,0) after three
  testing::deliver_one_step(sc, w);
  EXPECT_EQ(side(w, Cell{2, 0}, Dir::south), SideState::closed);
  EXPECT_EQ(side(w, Cell{1, 0}, Dir::south), SideState::open);
  testing::deliver_one_step(sc, w);
  EXPECT_EQ(side(w, Cell{1, 0}, Dir::south), SideState::closed);
  testing::deliver_one_step(sc, w);
  EXPECT_EQ(side(w, Cell{0, 0}, Dir::south), SideState::closed);
  // the block goes in: the side it touches is done at once, the next one becomes a corner
  testing::place(sc, w, Cell{3, -1});
  EXPECT_EQ(side(w, Cell{3, 0}, Dir::south), SideState::done);
  EXPECT_EQ(side(w, Cell{2, 0}, Dir::south), SideState::closed);
  testing::deliver_one_step(sc, w);
  EXPECT_EQ(side(w, Cell{2, 0}, Dir::south), SideState::corner);
  EXPECT_EQ(side(w, Cell{1, 0}, Dir::south), SideState::closed);
  EXPECT_EQ(side(w, Cell{0, 0}, Dir::south), SideState::closed);
  // the new block: north done, east open (f of the north block's open east), west corner
  // (f of its done west), south open (nothing beside that side)
  EXPECT_EQ(side(w, Cell{3, -1}, Dir::north), SideState::done);
  EXPECT_EQ(side(w, Cell{3, -1}, Dir::east), SideState::open);
  EXPECT_EQ(side(w, Cell{3, -1}, Dir::west), SideState::corner);
  EXPECT_EQ(side(w, Cell{3, -1}, Dir::south), SideState::open);
  // robots are now told yes only next to the new block
  EXPECT_EQ(comm::peek(sc, w, w.block_at(Cell{2, 0}), Dir::south), Answer::yes);
  EXPECT_EQ(comm::peek(sc, w, w.block_at(Cell{1, 0}), Dir::south), Answer::no);
}

TEST(RowConsultation, CommunicativeBlocksNeverGrantTwoSitesInAnOpenRow) {
  for (const int delay : {0, 1, 3}) {
    const world::Scenario sc = unbounded(delay);
    world::World w = fig6_structure(sc);
    // two robots ask at once at the two ends of the open row below
    const world::BlockId west = w.block_at(Cell{0, 0});
    const world::BlockId east = w.block_at(Cell{3, 0});
    Answer a_w = comm::answer(sc, w, west, Dir::south);
    Answer a_e = comm::answer(sc, w, east, Dir::south);
    for (int i = 0; i < 50; ++i) {
      testing::deliver_one_step(sc, w);
      a_w = comm::answer(sc, w, west, Dir::south);
      a_e = comm::answer(sc, w, east, Dir::south);
    }
    EXPECT_FALSE(a_w == Answer::yes && a_e == Answer::yes) << "delay " << delay;
    EXPECT_TRUE(a_w == Answer::yes || a_e == Answer::yes) << "one of them must be granted, delay " << delay;
  }
}

TEST(RowConsultation, ARowOfOneBlockGrantsAtOnce) {
  const world::Scenario sc = unbounded(5);
  world::World w = testing::bare_world(sc);
  EXPECT_EQ(comm::answer(sc, w, w.block_at(Cell{0, 0}), Dir::north), Answer::yes);
}

TEST(RowConsultation, AGuardThatKnowsTheRowHoldsABlockDenies) {
  const world::Scenario sc = unbounded(1);
  world::World w = fig6_structure(sc);
  testing::place(sc, w, Cell{3, -1});  // placed without asking: (0..2, 0) still think "open"
  testing::deliver_until_idle(sc, w);
  // attached(S) reached (2,0) only; (0,0) and (1,0) are open, yet the consultation learns
  EXPECT_EQ(side(w, Cell{0, 0}, Dir::south), SideState::open);
  const world::BlockId west = w.block_at(Cell{0, 0});
  EXPECT_EQ(comm::answer(sc, w, west, Dir::south), Answer::wait);
  testing::deliver_until_idle(sc, w);
  EXPECT_EQ(comm::answer(sc, w, west, Dir::south), Answer::no);
  EXPECT_EQ(side(w, Cell{0, 0}, Dir::south), SideState::closed);
  EXPECT_EQ(side(w, Cell{1, 0}, Dir::south), SideState::closed) << "the denial teaches the blocks it passes";
}

TEST(RowConsultation, BlocksRefuseSitesOutsideTheTarget) {
  const io::LoadedShape u = io::parse_text_grid("M#\n##\n", "t");
  world::Params p;
  const world::Scenario sc = sim::shape_scenario(u.shape, p);
  world::World w = testing::bare_world(sc);
  EXPECT_EQ(comm::answer(sc, w, w.block_at(Cell{0, 0}), Dir::north), Answer::no);
  EXPECT_EQ(comm::answer(sc, w, w.block_at(Cell{0, 0}), Dir::west), Answer::no);
  EXPECT_EQ(comm::answer(sc, w, w.block_at(Cell{0, 0}), Dir::east), Answer::yes);
}

/// A U: the base row y = 0 (x = 0..5) under two arms x = 0..1 and x = 4..5, y = 1..3.
world::Scenario u_scenario(bool literal) {
  const io::LoadedShape u = io::parse_text_grid(
      "##..##\n"
      "##..##\n"
      "##..##\n"
      "M#####\n",
      "u");
  world::Params p;
  p.message_delay = 1;
  p.literal_rules = literal;
  return sim::shape_scenario(u.shape, p);
}

TEST(SegmentScoping, CloseStopsAtTheEndOfTheRowSegmentSoTheOtherArmCanStart) {
  const world::Scenario sc = u_scenario(false);
  world::World w = testing::bare_world(sc);
  for (int x = 1; x <= 5; ++x) testing::place(sc, w, Cell{x, 0});
  testing::deliver_until_idle(sc, w);
  // the left arm's first block: the row segment over it is x = 0..1, so only two guards
  const world::BlockId guard = w.block_at(Cell{0, 0});
  while (comm::answer(sc, w, guard, Dir::north) == Answer::wait) testing::deliver_one_step(sc, w);
  ASSERT_EQ(comm::answer(sc, w, guard, Dir::north), Answer::yes);
  testing::deliver_until_idle(sc, w);
  EXPECT_EQ(side(w, Cell{1, 0}, Dir::north), SideState::closed);
  EXPECT_EQ(side(w, Cell{4, 0}, Dir::north), SideState::open) << "the right arm's segment is another segment";
  EXPECT_EQ(side(w, Cell{5, 0}, Dir::north), SideState::open);
  EXPECT_EQ(side(w, Cell{2, 0}, Dir::north), SideState::closed) << "it faces a cell outside the target";
  // the right arm is granted independently
  const world::BlockId right = w.block_at(Cell{5, 0});
  while (comm::answer(sc, w, right, Dir::north) == Answer::wait) testing::deliver_one_step(sc, w);
  EXPECT_EQ(comm::answer(sc, w, right, Dir::north), Answer::yes);
}

TEST(SegmentScoping, TheLiteralRulesCarryClosedAcrossTheGapIntoTheOtherArm) {
  const world::Scenario sc = u_scenario(true);
  world::World w = testing::bare_world(sc);
  for (int x = 1; x <= 5; ++x) testing::place(sc, w, Cell{x, 0});
  testing::deliver_until_idle(sc, w);
  const world::BlockId guard = w.block_at(Cell{0, 0});
  while (comm::answer(sc, w, guard, Dir::north) == Answer::wait) testing::deliver_one_step(sc, w);
  ASSERT_EQ(comm::answer(sc, w, guard, Dir::north), Answer::yes);
  testing::deliver_until_idle(sc, w);
  EXPECT_EQ(side(w, Cell{5, 0}, Dir::north), SideState::closed) << "the literal close(S) runs the whole row";
}

TEST(SegmentScoping, LiteralRulesLeaveCompoundShapesUnfinishedAndTheScopedRulesFinishThem) {
  // the paper's rules, taken literally, stall on U, comb, spiral and C-ring shapes; kept as tests
  for (const char* name : {"u.txt", "comb.txt", "spiral.txt", "ring_c.txt", "mit.txt"}) {
    const io::LoadedShape s = io::load_shape_file(std::string(SWARMBUILD_SOURCE_DIR) + "/examples/shapes/" + name);
    for (const bool literal : {true, false}) {
      world::Params p;
      p.robots = 20;
      p.literal_rules = literal;
      const testing::CheckedRun r = testing::run_checked(sim::shape_scenario(s.shape, p));
      if (literal) {
        EXPECT_FALSE(r.summary.completed) << name;
        EXPECT_TRUE(r.summary.stuck) << name << ": a run that cannot progress is reported stuck";
      } else {
        EXPECT_TRUE(r.summary.completed) << name;
        EXPECT_TRUE(r.violations.empty()) << name << ": " << (r.violations.empty() ? "" : r.violations.front());
      }
    }
  }
}

TEST(GrantableSites, TheMarkerAloneOffersItsFourNeighbours) {
  const world::Scenario sc = unbounded(1);
  const world::World w = testing::bare_world(sc);
  std::vector<Cell> sites = comm::grantable_sites(sc, w);
  std::sort(sites.begin(), sites.end());
  const std::vector<Cell> expected = {Cell{-1, 0}, Cell{0, -1}, Cell{0, 1}, Cell{1, 0}};
  EXPECT_EQ(sites, expected);
}

TEST(GrantableSites, AClosedRowOffersOnlyTheCellsBesideItsBlocks) {
  const world::Scenario sc = unbounded(0);
  world::World w = fig6_structure(sc);
  ASSERT_EQ(comm::answer(sc, w, w.block_at(Cell{3, 0}), Dir::south), Answer::yes);
  testing::place(sc, w, Cell{3, -1});
  // the paper's Fig. 6B: below the lower row only (2,-1) next to the new block, plus the new
  // block's own east and south, the top row's north side, and the two ends of the rows
  std::vector<Cell> sites = comm::grantable_sites(sc, w);
  EXPECT_NE(std::find(sites.begin(), sites.end(), Cell{2, -1}), sites.end());
  EXPECT_EQ(std::find(sites.begin(), sites.end(), Cell{1, -1}), sites.end());
  EXPECT_EQ(std::find(sites.begin(), sites.end(), Cell{0, -1}), sites.end());
  EXPECT_NE(std::find(sites.begin(), sites.end(), Cell{3, -2}), sites.end());
  EXPECT_NE(std::find(sites.begin(), sites.end(), Cell{4, -1}), sites.end());
}

}  // namespace
}  // namespace swarmbuild
