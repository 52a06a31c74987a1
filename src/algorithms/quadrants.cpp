#include "swarmbuild/algorithms/quadrants.hpp"

namespace swarmbuild::algorithms {

namespace {

int mod4(int k) { return ((k % 4) + 4) % 4; }

/// The side of the remaining structure that hangs on arm `a` when quadrant a - 2 is taken: the
/// arm, sector a - 1's components touching it, sector a's touching it alone.
Tally side_a(const QuadrantCensus& c, int k) {
  Tally t = c.arms[mod4(k + 2)];
  t += c.sectors[mod4(k + 1)].second_only;
  t += c.sectors[mod4(k + 1)].both;
  t += c.sectors[mod4(k + 2)].first_only;
  return t;
}

Tally side_b(const QuadrantCensus& c, int k) {
  Tally t = c.arms[mod4(k + 3)];
  t += c.sectors[mod4(k + 3)].first_only;
  t += c.sectors[mod4(k + 3)].both;
  t += c.sectors[mod4(k + 2)].second_only;
  return t;
}

Quadrant quadrant(const QuadrantCensus& c, int k) {
  Tally q{1, c.faulty_is_marker};
  q += c.arms[mod4(k)];
  q += c.arms[mod4(k + 1)];
  q += c.sectors[mod4(k)].total();
  // components that touch only the arms taken away would float free
  q += c.sectors[mod4(k + 1)].first_only;
  q += c.sectors[mod4(k + 3)].second_only;
  std::uint8_t extra = world::kTakesBefore | world::kTakesAfter;
  // the two remaining arms stay joined only through a component touching both
  const Tally a = side_a(c, k);
  const Tally b = side_b(c, k);
  if (!q.marker && c.sectors[mod4(k + 2)].both.blocks == 0 && a.blocks > 0 && b.blocks > 0) {
    if (a.marker) {
      q += b;
      extra |= world::kTakesSideB;
    } else {
      q += a;
      extra |= world::kTakesSideA;
    }
  }
  return Quadrant{q.blocks, q.marker, extra};
}

}  // namespace

QuadrantChoice choose_quadrant(const QuadrantCensus& census) {
  QuadrantChoice out;
  for (int k = 0; k < 4; ++k) {
    out.quadrants[k] = quadrant(census, k);
    const Quadrant& q = out.quadrants[k];
    if (q.marker) continue;
    if (out.chosen < 0 || q.blocks < out.quadrants[out.chosen].blocks) out.chosen = k;
  }
  return out;
}

bool in_quadrant(const QuadrantPlace& p, int k, std::uint8_t extra) {
  switch (p.kind) {
    case QuadrantPlace::Kind::faulty:
      return true;
    case QuadrantPlace::Kind::arm: {
      const int a = mod4(p.index - k);
      return a == 0 || a == 1 || (a == 2 && (extra & world::kTakesSideA)) || (a == 3 && (extra & world::kTakesSideB));
    }
    case QuadrantPlace::Kind::sector:
      break;
  }
  const bool first_only = p.first && !p.second;
  const bool second_only = p.second && !p.first;
  switch (mod4(p.index - k)) {
    case 0:
      return true;
    case 1:  // between arm k + 1 (taken) and arm k + 2
      return first_only || ((extra & world::kTakesSideA) != 0);
    case 2:  // between the two remaining arms
      return ((extra & world::kTakesSideA) && !second_only) || ((extra & world::kTakesSideB) && !first_only);
    default:  // 3: between arm k + 3 and arm k (taken)
      return second_only || ((extra & world::kTakesSideB) != 0);
  }
}

}  // namespace swarmbuild::algorithms
