// Algorithm 2 over faulty links (docs/faults.md): block-to-block transmissions lost with
// probability message_loss or delayed by up to message_jitter extra steps. Links acknowledge,
// retransmit and deliver in order, so the row consultation stays safe (never two first blocks in
// one row segment, never an illegal attachment) and construction still completes.

#include <gtest/gtest.h>

#include "../../src/algorithms/communicative/links.hpp"  // the links' own interface, private to the library
#include "support/test_support.hpp"
#include "swarmbuild/algorithms/communicative.hpp"
#include "swarmbuild/io/shape_file.hpp"
#include "swarmbuild/sim/random_shape.hpp"

namespace swarmbuild {
namespace {

using algorithms::communicative::Answer;
using lattice::Cell;
using lattice::Dir;
namespace comm = algorithms::communicative;

world::Scenario faulty_unbounded(int delay, double loss, int jitter, std::uint64_t seed) {
  world::Params p;
  p.message_delay = delay;
  p.message_loss = loss;
  p.message_jitter = jitter;
  p.seed = seed;
  return sim::unbounded_scenario(1000, p);
}

/// Fig. 6A's two rows, x = 0..3 (y = 0) and x = 0..3 (y = 1), with every message delivered.
world::World two_rows(const world::Scenario& sc) {
  world::World w = testing::bare_world(sc);
  for (int x = 1; x <= 3; ++x) testing::place(sc, w, Cell{x, 0});
  for (int x = 0; x <= 3; ++x) testing::place(sc, w, Cell{x, 1});
  testing::deliver_until_idle(sc, w);
  return w;
}

TEST(FaultyLinks, BlocksNeverGrantTwoSitesInAnOpenRowWhateverIsLostOrDelayed) {
  int granted = 0;
  for (const int delay : {0, 1, 3})
    for (const double loss : {0.0, 0.3, 0.6})
      for (const int jitter : {0, 2, 7})
        for (std::uint64_t seed = 1; seed <= 8; ++seed) {
          if (loss == 0.0 && jitter == 0) continue;
          const world::Scenario sc = faulty_unbounded(delay, loss, jitter, seed);
          world::World w = two_rows(sc);
          const world::BlockId west = w.block_at(Cell{0, 0});
          const world::BlockId east = w.block_at(Cell{3, 0});
          // two robots ask at once at the two ends of the open row below, and keep asking
          Answer a_w = comm::answer(sc, w, west, Dir::south);
          Answer a_e = comm::answer(sc, w, east, Dir::south);
          for (int i = 0; i < 3000; ++i) {
            testing::deliver_one_step(sc, w);
            a_w = comm::answer(sc, w, west, Dir::south);
            a_e = comm::answer(sc, w, east, Dir::south);
            ASSERT_FALSE(a_w == Answer::yes && a_e == Answer::yes)
                << "delay " << delay << " loss " << loss << " jitter " << jitter << " seed " << seed;
          }
          EXPECT_TRUE(a_w == Answer::yes || a_e == Answer::yes)
              << "one must be granted: delay " << delay << " loss " << loss << " jitter " << jitter << " seed " << seed;
          granted += a_w == Answer::yes || a_e == Answer::yes ? 1 : 0;
        }
  EXPECT_GT(granted, 0);
}

TEST(FaultyLinks, EveryMessageArrivesOnceWhateverIsLost) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const world::Scenario sc = faulty_unbounded(1, 0.5, 3, seed);
    world::World w = testing::bare_world(sc);
    // a row of eleven blocks, then a row under it from the east: each block under the row sends
    // attached(S) both ways along it
    for (int x = 1; x <= 10; ++x) testing::place(sc, w, Cell{x, 0});
    for (int x = 10; x >= 0; --x) testing::place(sc, w, Cell{x, -1});
    ASSERT_GT(w.counters.messages_sent, 10);
    testing::deliver_until_idle(sc, w);
    EXPECT_TRUE(w.messages.empty());
    EXPECT_EQ(w.counters.messages_delivered, w.counters.messages_sent) << "seed " << seed;
    EXPECT_GT(w.faults.messages_lost, 0);
    EXPECT_GT(w.faults.retransmissions, 0);
    for (const world::LinkState& l : w.faults.link_states) {
      EXPECT_TRUE(l.unacked.empty());
      EXPECT_TRUE(l.early.empty());
      EXPECT_EQ(l.expected, l.next_seq) << "the receiving end took every message the link numbered";
    }
  }
}

TEST(FaultyLinks, MessagesOnOneLinkAreDeliveredInTheOrderSentEvenWhenTheyOvertake) {
  std::int64_t overtaken = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const world::Scenario sc = faulty_unbounded(1, seed % 2 == 0 ? 0.3 : 0.0, 6, seed);
    world::World w = testing::bare_world(sc);
    const world::BlockId east = w.add_block(Cell{1, 0});
    // twenty messages from the marker to its east neighbour, sent in one step, numbered by epoch
    for (std::uint32_t i = 0; i < 20; ++i) {
      world::Message m;
      m.kind = world::MessageKind::close;
      m.side = Dir::north;
      m.travel = Dir::east;
      m.to = east;
      m.epoch = i;
      comm::link_send(sc, w, m);
    }
    std::vector<std::uint32_t> arrived;
    std::vector<world::Message> up;
    for (int step = 0; step < 5000 && (!w.messages.empty() || !w.immediate.empty()); ++step) {
      ++w.step;
      for (std::deque<world::Message>* q : {&w.immediate, &w.messages})
        while (!q->empty() && q->front().due <= w.step) {
          const world::Message t = q->front();
          q->pop_front();
          up.clear();
          comm::link_receive(sc, w, t, up);
          for (const world::Message& u : up) arrived.push_back(u.epoch);
        }
      for (const world::LinkState& l : w.faults.link_states) overtaken += static_cast<std::int64_t>(l.early.size());
    }
    ASSERT_EQ(arrived.size(), 20U) << "seed " << seed;
    for (std::uint32_t i = 0; i < 20; ++i) EXPECT_EQ(arrived[i], i) << "seed " << seed;
  }
  EXPECT_GT(overtaken, 0) << "jitter should make some messages overtake others";
}

TEST(FaultyLinks, RandomShapesAreBuiltExactlyAndLegallyUnderLossAndJitter) {
  const int shapes = testing::env_int("SWARMBUILD_FAULTY_LINK_SHAPES", 12);
  for (int i = 0; i < shapes; ++i) {
    world::Rng rng(static_cast<std::uint64_t>(100 + i));
    const shape::Shape target = sim::random_shape(rng, 40 + 8 * i);
    world::Params p;
    p.robots = 3 + i % 10;
    p.seed = static_cast<std::uint64_t>(i + 1);
    p.message_delay = i % 3;
    p.message_loss = i % 4 == 0 ? 0.3 : 0.1 * (i % 3);
    p.message_jitter = i % 2 == 0 ? 4 : 0;
    if (p.message_loss == 0.0 && p.message_jitter == 0) p.message_jitter = 2;
    p.attach_time = 1 + i % 3;
    const world::Scenario sc = sim::shape_scenario(target, p);
    const auto r = testing::run_checked(sc, 1);
    EXPECT_TRUE(r.violations.empty()) << "shape " << i << ": " << r.violations.front() << testing::describe(sc);
    EXPECT_TRUE(r.summary.completed) << "shape " << i << ": " << r.summary.stuck_reason << testing::describe(sc);
  }
}

TEST(FaultyLinks, ASquareAndACompoundShapeCompleteUnderThirtyPercentLoss) {
  const io::LoadedShape u = io::parse_text_grid(
      "####.......####\n####.......####\n####.......####\n####.......####\n"
      "####.......####\n####.......####\n####.......####\n####.......####\n"
      "###############\n###############\n#######M#######\n###############\n",
      "u");
  for (std::uint64_t seed = 1; seed <= 6; ++seed)
    for (const int jitter : {0, 5}) {
      world::Params p;
      p.seed = seed;
      p.message_loss = 0.3;
      p.message_jitter = jitter;
      for (const world::Scenario& sc : {sim::square_scenario(15, p), sim::shape_scenario(u.shape, p)}) {
        const auto r = testing::run_checked(sc, 1);
        EXPECT_TRUE(r.violations.empty()) << r.violations.front();
        EXPECT_TRUE(r.summary.completed) << "seed " << seed << ": " << r.summary.stuck_reason;
        EXPECT_GT(r.summary.messages_lost, 0);
        EXPECT_GT(r.summary.retransmissions, 0);
      }
    }
}

TEST(FaultyLinks, TheSameSeedGivesTheSameRun) {
  world::Params p;
  p.seed = 9;
  p.message_loss = 0.2;
  p.message_jitter = 3;
  const world::Scenario sc = sim::square_scenario(11, p);
  world::World a = sim::make_world(sc);
  world::World b = sim::make_world(sc);
  const auto sa = experiments::run(sc, a);
  const auto sb = experiments::run(sc, b);
  EXPECT_EQ(sa.steps, sb.steps);
  EXPECT_EQ(sa.messages_lost, sb.messages_lost);
  EXPECT_EQ(a.block_cells(), b.block_cells());
}

TEST(FaultyLinks, AMessageAwaitingRetransmissionKeepsTheStallClockStopped) {
  world::Params p;
  p.message_loss = 0.9;
  p.seed = 3;
  const world::Scenario sc = sim::square_scenario(5, p);
  world::World w = testing::bare_world(sc);
  testing::place(sc, w, Cell{1, 0});
  testing::place(sc, w, Cell{1, 1});  // attached(S) from (1, 0) to the marker
  // with the data lost, only the sender's timer waits in the queue: still in flight
  ASSERT_FALSE(w.messages.empty());
  bool only_timers = false;
  for (int s = 0; s < 2000 && !w.messages.empty(); ++s) {
    testing::deliver_one_step(sc, w);
    bool all_timers = !w.messages.empty();
    for (const world::Message& m : w.messages) all_timers = all_timers && m.link == world::LinkRole::retransmit;
    only_timers = only_timers || all_timers;
  }
  EXPECT_TRUE(only_timers) << "some step had nothing but a timer in flight";
  EXPECT_TRUE(w.messages.empty()) << "and the messages got through in the end";
  EXPECT_EQ(w.counters.messages_delivered, w.counters.messages_sent);
}

}  // namespace
}  // namespace swarmbuild
