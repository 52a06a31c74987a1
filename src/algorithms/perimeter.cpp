#include "swarmbuild/algorithms/perimeter.hpp"

namespace swarmbuild::algorithms {

using lattice::left_of;

Dir arrival_heading(const LocalView& view) {
  // prefer a wall on the left with the way ahead open
  for (const Dir d : lattice::kAllDirs)
    if (view.block(left_of(d)) && !view.block(d)) return d;
  // boxed in on three sides: face the one open side
  for (const Dir d : lattice::kAllDirs)
    if (!view.block(d)) return d;
  return Dir::east;
}

Corner corner_at(const LocalView& view, Dir heading) {
  // not against a wall: a diagonal cell on the way round a convex corner
  if (!view.block(left_of(heading))) return Corner::none;
  if (view.block(heading)) return Corner::right;
  if (!view.block(heading, left_of(heading))) return Corner::left;
  return Corner::none;
}

}  // namespace swarmbuild::algorithms
