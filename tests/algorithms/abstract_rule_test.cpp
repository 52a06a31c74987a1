// The abstract check of docs/decisions/0002: instant messages, an omniscient rule. A cell may
// be added iff, for each axis, it has a placed neighbour along that axis or its line along that
// axis holds no block yet. "Line" is the target's row/column segment (the scoped rule) or the
// whole lattice line (the paper's rule taken literally). Random valid shapes, random orders.

#include <gtest/gtest.h>

#include <unordered_map>
#include <unordered_set>

#include "support/test_support.hpp"
#include "swarmbuild/sim/random_shape.hpp"

namespace swarmbuild {
namespace {

using lattice::Cell;
using lattice::Dir;

struct Model {
  const shape::Shape& target;
  bool literal;
  std::unordered_set<Cell> placed;
  std::unordered_map<std::int64_t, int> line_count;

  /// An id for the line through `c` along `horizontal`: the segment's first cell, or the lattice line.
  std::int64_t line(Cell c, bool horizontal) const {
    if (literal) return horizontal ? (std::int64_t{c.y} << 1) : ((std::int64_t{c.x} << 1) | 1);
    const Dir back = horizontal ? Dir::west : Dir::south;
    while (target.contains(lattice::neighbour(c, back))) c = lattice::neighbour(c, back);
    return ((std::int64_t{c.x} * 1'000'003 + c.y) << 1) | (horizontal ? 0 : 1);
  }
  void add(Cell c) {
    placed.insert(c);
    ++line_count[line(c, true)];
    ++line_count[line(c, false)];
  }
  bool allowed(Cell p) const {
    for (const bool horizontal : {true, false}) {
      const Dir a = horizontal ? Dir::east : Dir::north;
      const bool beside =
          placed.count(lattice::neighbour(p, a)) || placed.count(lattice::neighbour(p, lattice::opposite(a)));
      const auto it = line_count.find(line(p, horizontal));
      if (!beside && it != line_count.end() && it->second > 0) return false;
    }
    return true;
  }
  /// Adds allowed cells in random order until none is left; true when the target is complete.
  bool run(world::Rng& rng) {
    add(Cell{0, 0});
    for (;;) {
      std::vector<Cell> sites;
      for (const Cell c : target.cells())
        if (!placed.count(c) && allowed(c)) {
          bool touches = false;
          for (const Dir d : lattice::kAllDirs) touches = touches || placed.count(lattice::neighbour(c, d));
          if (touches) sites.push_back(c);
        }
      if (sites.empty()) return static_cast<std::int64_t>(placed.size()) == target.size();
      add(sites[rng.below(static_cast<std::uint32_t>(sites.size()))]);
    }
  }
};

TEST(AbstractRule, TheScopedRuleCompletesEveryRandomShapeWhereTheLiteralRuleOftenStalls) {
  world::Rng rng(7);
  const int shapes = testing::env_int("SWARMBUILD_ABSTRACT_SHAPES", 400);
  int literal_stalls = 0;
  for (int i = 0; i < shapes; ++i) {
    const shape::Shape target = sim::random_shape(rng, 10 + static_cast<int>(rng.below(150)));
    for (int order = 0; order < 3; ++order) {
      Model scoped{target, false, {}, {}};
      ASSERT_TRUE(scoped.run(rng)) << testing::describe(sim::shape_scenario(target, {}));
    }
    Model literal{target, true, {}, {}};
    if (!literal.run(rng)) ++literal_stalls;
  }
  std::printf("literal rule stalled on %d of %d random valid shapes\n", literal_stalls, shapes);
  EXPECT_GT(literal_stalls, shapes / 20);
}

}  // namespace
}  // namespace swarmbuild
