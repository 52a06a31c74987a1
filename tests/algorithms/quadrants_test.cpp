// Error correction's quadrants (§7.2, Fig. 13): the blocks' survey (messages, algorithms/
// communicative/survey.cpp) against a centralised computation written here from the paper's
// description, on hand-made structures, Fig. 13's kind of structure, and random ones; and the
// chosen quadrant can always be taken away far enough to free the faulty block.

#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "support/test_support.hpp"
#include "swarmbuild/algorithms/communicative.hpp"
#include "swarmbuild/algorithms/engine.hpp"
#include "swarmbuild/algorithms/quadrants.hpp"
#include "swarmbuild/algorithms/removal.hpp"
#include "swarmbuild/sim/random_shape.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"

namespace swarmbuild {
namespace {

using lattice::Cell;
using lattice::Dir;
using CellSet = std::set<std::pair<int, int>>;

std::pair<int, int> key(Cell c) { return {c.x, c.y}; }
Cell cell(std::pair<int, int> k) { return Cell{k.first, k.second}; }

// --- the oracle: the paper's description, by explicit sets and breadth-first searches

struct OracleQuadrant {
  CellSet cells;
  bool marker = false;
};
struct Oracle {
  std::array<OracleQuadrant, 4> quadrants;
  int chosen = -1;
};

/// The connected pieces of `cells` (4-adjacency).
std::vector<CellSet> pieces(const CellSet& cells) {
  std::vector<CellSet> out;
  CellSet seen;
  for (const auto& start : cells) {
    if (seen.count(start)) continue;
    CellSet piece;
    std::vector<std::pair<int, int>> todo{start};
    seen.insert(start);
    while (!todo.empty()) {
      const auto c = todo.back();
      todo.pop_back();
      piece.insert(c);
      for (const Dir d : lattice::kAllDirs) {
        const auto n = key(lattice::neighbour(cell(c), d));
        if (cells.count(n) && !seen.count(n)) {
          seen.insert(n);
          todo.push_back(n);
        }
      }
    }
    out.push_back(piece);
  }
  return out;
}

Oracle oracle(const CellSet& structure, Cell faulty) {
  const std::pair<int, int> marker{0, 0};
  // arms: from F in each direction while blocks continue
  std::array<CellSet, 4> arms;
  CellSet cross{key(faulty)};
  for (const Dir d : lattice::kAllDirs) {
    for (Cell c = lattice::neighbour(faulty, d); structure.count(key(c)); c = lattice::neighbour(c, d)) {
      arms[lattice::index(d)].insert(key(c));
      cross.insert(key(c));
    }
  }
  CellSet rest;
  for (const auto& c : structure)
    if (!cross.count(c)) rest.insert(c);
  // each component lies in the sector whose arms it touches from that sector's side
  std::array<std::vector<CellSet>, 4> sectors;
  for (const CellSet& comp : pieces(rest)) {
    std::set<int> touched;
    for (const auto& c : comp)
      for (int a = 0; a < 4; ++a)
        for (const auto& arm_cell : arms[a]) {
          // sector a lies toward arm a + 1 from arm a, sector a - 1 toward arm a - 1
          if (key(lattice::neighbour(cell(arm_cell), lattice::dir_from_index(a + 1))) == c) touched.insert(a);
          if (key(lattice::neighbour(cell(arm_cell), lattice::dir_from_index(a + 3))) == c) touched.insert((a + 3) % 4);
        }
    EXPECT_EQ(touched.size(), 1U) << "a component touching the arms from two sectors (a hole?)";
    if (!touched.empty()) sectors[*touched.begin()].push_back(comp);
  }
  Oracle out;
  for (int k = 0; k < 4; ++k) {
    CellSet q{key(faulty)};
    q.insert(arms[k].begin(), arms[k].end());
    q.insert(arms[(k + 1) % 4].begin(), arms[(k + 1) % 4].end());
    for (const CellSet& comp : sectors[k]) q.insert(comp.begin(), comp.end());
    // what would be left without any remaining arm floats free: it goes too
    const auto add_pieces_without = [&](auto keep) {
      CellSet left;
      for (const auto& c : structure)
        if (!q.count(c)) left.insert(c);
      for (const CellSet& piece : pieces(left))
        if (!keep(piece)) q.insert(piece.begin(), piece.end());
    };
    add_pieces_without([&](const CellSet& piece) {
      return std::any_of(piece.begin(), piece.end(),
                         [&](const auto& c) { return arms[(k + 2) % 4].count(c) || arms[(k + 3) % 4].count(c); });
    });
    // and, unless the marker goes with the quadrant, whatever the marker's side would lose
    if (!q.count(marker)) add_pieces_without([&](const CellSet& piece) { return piece.count(marker) != 0; });
    out.quadrants[k] = OracleQuadrant{q, q.count(marker) != 0};
  }
  for (int k = 0; k < 4; ++k) {
    if (out.quadrants[k].marker) continue;
    if (out.chosen < 0 || out.quadrants[k].cells.size() < out.quadrants[out.chosen].cells.size()) out.chosen = k;
  }
  return out;
}

// --- the blocks' survey

/// A world holding `cells` (which include the marker, (0, 0)), placed outward from the marker.
world::World build(const world::Scenario& sc, const CellSet& cells) {
  world::World w = testing::bare_world(sc);
  CellSet placed{{0, 0}};
  std::vector<std::pair<int, int>> frontier{{0, 0}};
  for (std::size_t i = 0; i < frontier.size(); ++i)
    for (const Dir d : lattice::kAllDirs) {
      const auto n = key(lattice::neighbour(cell(frontier[i]), d));
      if (!cells.count(n) || placed.count(n)) continue;
      placed.insert(n);
      frontier.push_back(n);
      testing::place(sc, w, cell(n));
    }
  return w;
}

/// Runs the survey from the block at `faulty` to its end; the quadrant's cells as the blocks know them.
CellSet survey(const world::Scenario& sc, world::World& w, Cell faulty) {
  EXPECT_TRUE(algorithms::communicative::start_survey(sc, w, w.block_at(faulty)));
  testing::deliver_until_idle(sc, w);
  EXPECT_EQ(w.survey.stage, world::Survey::Stage::decided);
  CellSet q;
  for (std::uint32_t b = 0; b < w.block_cells().size(); ++b) {
    if (w.removed(world::BlockId{b})) continue;
    const auto it = w.survey.nodes.find(b);
    EXPECT_TRUE(it != w.survey.nodes.end() && it->second.decided) << "the choice missed a block";
    if (it != w.survey.nodes.end() && it->second.in_quadrant) q.insert(key(w.block_cells()[b]));
  }
  return q;
}

/// Checks the survey against the oracle on `cells` with faulty block `faulty`.
void expect_survey_matches(const CellSet& cells, Cell faulty, int delay, const std::string& what) {
  SCOPED_TRACE(what);
  world::Params p;
  p.message_delay = delay;
  std::vector<Cell> list;
  for (const auto& c : cells) list.push_back(cell(c));
  const world::Scenario sc = sim::shape_scenario(shape::Shape::from_cells(list, Cell{0, 0}), p);
  world::World w = build(sc, cells);
  const Oracle want = oracle(cells, faulty);
  const CellSet got = survey(sc, w, faulty);
  const world::QuadrantChoice& choice = w.survey.choice;
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(choice.quadrants[k].blocks, want.quadrants[k].cells.size()) << "quadrant " << k;
    EXPECT_EQ(choice.quadrants[k].marker, want.quadrants[k].marker) << "quadrant " << k;
  }
  ASSERT_EQ(choice.chosen, want.chosen);
  if (want.chosen >= 0) {
    EXPECT_EQ(got, want.quadrants[want.chosen].cells);
  } else {
    EXPECT_TRUE(got.empty());
  }
}

CellSet from_rows(const std::vector<std::string>& rows, Cell& marker_out, Cell& faulty_out) {
  // 'M' the marker, '*' the faulty block, '#' other blocks; the top row first
  CellSet raw;
  Cell m{0, 0}, f{0, 0};
  for (std::size_t r = 0; r < rows.size(); ++r)
    for (std::size_t x = 0; x < rows[r].size(); ++x) {
      const char ch = rows[r][x];
      if (ch == '.' || ch == ' ') continue;
      const Cell c{static_cast<int>(x), static_cast<int>(rows.size() - 1 - r)};
      if (ch == 'M') m = c;
      if (ch == '*') f = c;
      raw.insert(key(c));
    }
  CellSet out;
  for (const auto& c : raw) out.insert({c.first - m.x, c.second - m.y});
  marker_out = Cell{0, 0};
  faulty_out = Cell{f.x - m.x, f.y - m.y};
  return out;
}

TEST(Quadrants, ChooseFromACensusCountsWhatWouldFloatFree) {
  // F with arms east (2 blocks) and north (1, holding nothing else) and west (1, the marker)
  world::QuadrantCensus c;
  c.arms[0] = {2, false};
  c.arms[1] = {1, false};
  c.arms[2] = {1, true};
  c.sectors[0].both = {1, false};  // the north-east diagonal
  const world::QuadrantChoice q = algorithms::choose_quadrant(c);
  // quadrant 0 (NE): F, the east and north arms, the diagonal = 5
  EXPECT_EQ(q.quadrants[0].blocks, 5U);
  EXPECT_FALSE(q.quadrants[0].marker);
  // quadrant 1 (NW): F, north and west arms: holds the marker
  EXPECT_TRUE(q.quadrants[1].marker);
  // quadrant 3 (SE): F, the east arm (the south one is empty), and then the north arm and the
  // diagonal would hang on the west arm through F alone: the side without the marker goes too
  EXPECT_EQ(q.quadrants[3].blocks, 5U);
  EXPECT_EQ(q.quadrants[3].extra & world::kTakesSideA, world::kTakesSideA);
  EXPECT_FALSE(q.quadrants[3].marker);
  EXPECT_EQ(q.chosen, 0);  // a tie goes to the lower number
}

TEST(Quadrants, SurveyMatchesTheOracleOnSmallHandMadeStructures) {
  const std::vector<std::vector<std::string>> cases = {
      {"M*"},
      {"M*#"},
      {"###", "M*#", "###"},
      {"#####", "##*##", "M####"},
      {"..#..", ".###.", "M#*##", ".###.", "..#.."},
  };
  for (std::size_t i = 0; i < cases.size(); ++i)
    for (const int delay : {0, 1, 3}) {
      Cell marker, faulty;
      const CellSet cells = from_rows(cases[i], marker, faulty);
      expect_survey_matches(cells, faulty, delay, "case " + std::to_string(i) + " delay " + std::to_string(delay));
    }
}

// Fig. 13's kind of structure. The east arm of * runs along an edge (nothing above its second
// and third blocks), so the blocks above it further along hang on it alone; they reach past the
// arm's end and down below it; the marker lies on the west arm, so the two quadrants beside
// that arm hold it.
const std::vector<std::string> kFig13 = {
    "######........",  //
    "######.#####..",  //
    "#####..#######",  //
    "M##*########.#",  //
    "######.......#",  //
    "####.........#",  //
    "####..........",  //
};

TEST(Quadrants, ReproduceTheChoiceOfFig13) {
  Cell marker, faulty;
  const CellSet cells = from_rows(kFig13, marker, faulty);
  const Oracle o = oracle(cells, faulty);
  // (C) and (F): the quadrants either side of the marker's arm hold it
  EXPECT_TRUE(o.quadrants[1].marker);
  EXPECT_TRUE(o.quadrants[2].marker);
  EXPECT_FALSE(o.quadrants[0].marker);
  EXPECT_FALSE(o.quadrants[3].marker);
  // (D): the quadrant above the east arm takes the blocks that reach round below its end
  const std::pair<int, int> below_end{13 - 0, 1 - 3};  // column 13, row 1 of the picture
  EXPECT_TRUE(o.quadrants[0].cells.count(below_end));
  // (E): the quadrant below the east arm takes them too: they would float free without the arm
  EXPECT_TRUE(o.quadrants[3].cells.count(below_end));
  EXPECT_TRUE(o.quadrants[3].cells.count({10, 2}));  // above the arm, further along
  EXPECT_EQ(o.quadrants[0].cells.size(), 32U);
  EXPECT_EQ(o.quadrants[3].cells.size(), 29U);
  // the smaller of the two without the marker: (E)
  EXPECT_EQ(o.chosen, 3);
  for (const int delay : {0, 1, 4})
    expect_survey_matches(cells, faulty, delay, "Fig. 13, delay " + std::to_string(delay));
}

TEST(Quadrants, SurveyMatchesTheOracleOnRandomShapesAndFaultyBlocks) {
  const int shapes = testing::env_int("SWARMBUILD_STRESS_SHAPES", 60);
  world::Rng rng(7202);
  for (int i = 0; i < shapes; ++i) {
    const shape::Shape target = sim::random_shape(rng, 5 + static_cast<int>(rng.below(150)));
    CellSet cells;
    for (const Cell c : target.cells()) cells.insert(key(c));
    std::vector<Cell> list(target.cells().begin(), target.cells().end());
    for (int j = 0; j < 3; ++j) {
      const Cell faulty = list[rng.below(static_cast<std::uint32_t>(list.size()))];
      expect_survey_matches(cells, faulty, static_cast<int>(rng.below(4)),
                            "shape " + std::to_string(i) + " faulty (" + std::to_string(faulty.x) + ", " +
                                std::to_string(faulty.y) + ")");
    }
  }
}

TEST(Quadrants, SurveyCountsTheStructureAsItStandsWhileRobotsGoOnBuilding) {
  // robots keep building while the blocks survey: every block the survey reaches takes no new
  // neighbour until the choice reaches it, so the choice is the oracle's on the structure as it
  // stands then; afterwards nothing is attached next to the chosen quadrant
  const int shapes = testing::env_int("SWARMBUILD_STRESS_SHAPES", 60) / 3;
  world::Rng rng(16122026);
  struct Case {
    int robots, delay, attach;
  };
  for (int i = 0; i < shapes; ++i)
    for (const Case c : {Case{20, 1, 1}, Case{40, 3, 3}, Case{10, 0, 2}}) {
      world::Params p;
      p.robots = c.robots;
      p.message_delay = c.delay;
      p.attach_time = c.attach;
      p.seed = rng.next();
      p.repair_removers = 0.0;  // nobody takes the quadrant away: the survey's result stays to be read
      const shape::Shape target = sim::random_shape(rng, 20 + static_cast<int>(rng.below(200)));
      const world::Scenario sc = sim::shape_scenario(target, p);
      world::World w = sim::make_world(sc);
      const auto goal = static_cast<std::size_t>(2 + rng.below(static_cast<std::uint32_t>(target.size() - 2)));
      for (int s = 0; s < 200000 && w.block_count() < goal; ++s) sim::step(sc, w);
      ASSERT_GE(w.block_count(), goal);
      const std::vector<Cell> placed = w.structure_cells();
      const Cell faulty = placed[1 + rng.below(static_cast<std::uint32_t>(placed.size() - 1))];
      SCOPED_TRACE("shape " + std::to_string(i) + " robots " + std::to_string(c.robots) + " delay " +
                   std::to_string(c.delay) + " attach " + std::to_string(c.attach) + " blocks " +
                   std::to_string(placed.size()) + testing::describe(sc));
      ASSERT_TRUE(algorithms::communicative::start_survey(sc, w, w.block_at(faulty)));
      for (int s = 0; s < 200000 && w.survey.stage != world::Survey::Stage::decided; ++s) sim::step(sc, w);
      ASSERT_EQ(w.survey.stage, world::Survey::Stage::decided);
      // the choice spreads from the faulty block to every block
      const auto all_told = [&] {
        return std::all_of(w.survey.nodes.begin(), w.survey.nodes.end(),
                           [](const auto& n) { return n.second.decided; });
      };
      for (int s = 0; s < 200000 && !all_told(); ++s) sim::step(sc, w);
      ASSERT_TRUE(all_told()) << "stage " << static_cast<int>(w.survey.stage) << " faulty removed "
                              << w.removed(w.survey.faulty) << " nodes " << w.survey.nodes.size() << " undecided "
                              << std::count_if(w.survey.nodes.begin(), w.survey.nodes.end(),
                                               [](const auto& n) { return !n.second.decided; });
      CellSet cells;  // the structure the choice was made on (robots may have begun taking the quadrant away since)
      for (std::uint32_t b = 0; b < w.survey.placed_at_choice; ++b) cells.insert(key(w.block_cells()[b]));
      const Oracle want = oracle(cells, faulty);
      const world::QuadrantChoice& choice = w.survey.choice;
      for (int k = 0; k < 4; ++k) EXPECT_EQ(choice.quadrants[k].blocks, want.quadrants[k].cells.size()) << k;
      ASSERT_EQ(choice.chosen, want.chosen);
      CellSet q;
      for (const auto& [b, n] : w.survey.nodes)
        if (n.in_quadrant) q.insert(key(w.block_cells()[b]));
      ASSERT_EQ(q, want.quadrants[want.chosen].cells);
      // while the repair goes on, no block joins the quadrant's blocks still standing
      const std::size_t before = w.block_cells().size();
      for (int s = 0; s < 300 && w.survey.stage == world::Survey::Stage::decided; ++s) {
        sim::step(sc, w);
        if (w.survey.stage != world::Survey::Stage::decided) break;
        for (std::size_t b = before; b < w.block_cells().size(); ++b)
          for (const Dir d : lattice::kAllDirs) {
            const Cell n = lattice::neighbour(w.block_cells()[b], d);
            if (w.has_block(n) && w.block_at(n).value < before) {
              ASSERT_FALSE(q.count(key(n))) << "attached next to the quadrant";
            }
          }
      }
    }
}

TEST(Quadrants, TheChosenQuadrantAlwaysComesAwayFarEnoughToFreeTheFaultyBlock) {
  // robots take away, in a random order, any block of the quadrant that meets §7.1's criteria
  // (the rest of the structure stays): they never run out of such blocks before the faulty
  // block itself has come out
  const int shapes = testing::env_int("SWARMBUILD_STRESS_SHAPES", 60) * 3;
  world::Rng rng(99);
  for (int i = 0; i < shapes; ++i) {
    const shape::Shape target = sim::random_shape(rng, 3 + static_cast<int>(rng.below(200)));
    CellSet cells;
    for (const Cell c : target.cells()) cells.insert(key(c));
    std::vector<Cell> list;
    for (const Cell c : target.cells())
      if (c != Cell{0, 0}) list.push_back(c);
    const Cell faulty = list[rng.below(static_cast<std::uint32_t>(list.size()))];
    const Oracle o = oracle(cells, faulty);
    ASSERT_GE(o.chosen, 0);
    CellSet q = o.quadrants[o.chosen].cells;
    CellSet structure = cells;
    const auto view_of = [&](Cell c) {
      algorithms::LocalView v;
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx)
          if (structure.count({c.x + dx, c.y + dy})) v.set_block(dx, dy);
      return v;
    };
    while (structure.count(key(faulty))) {
      std::vector<std::pair<int, int>> can;
      for (const auto& c : q)
        if (structure.count(c) && algorithms::removable(view_of(cell(c)))) can.push_back(c);
      ASSERT_FALSE(can.empty()) << "no block of the quadrant can come out; shape " << i << " faulty (" << faulty.x
                                << ", " << faulty.y << ")";
      structure.erase(can[rng.below(static_cast<std::uint32_t>(can.size()))]);
      ASSERT_EQ(pieces(structure).size(), 1U);
    }
  }
}

}  // namespace
}  // namespace swarmbuild
