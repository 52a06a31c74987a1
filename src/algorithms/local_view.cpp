#include "swarmbuild/algorithms/local_view.hpp"

namespace swarmbuild::algorithms {

LocalView look(const world::Scenario& sc, const world::World& w, Cell p) {
  LocalView v;
  const bool fence = sc.params.algorithm == world::Algorithm::inert && sc.fenced();
  for (int oy = -1; oy <= 1; ++oy)
    for (int ox = -1; ox <= 1; ++ox) {
      const Cell c{p.x + ox, p.y + oy};
      if (w.has_block(c)) v.set_block(ox, oy);
      if ((ox != 0 || oy != 0) && (w.has_robot(c) || w.is_cache(c))) v.set_robot(ox, oy);
      if (fence && !sc.target.contains(c)) v.set_fenced_out(ox, oy);
    }
  return v;
}

}  // namespace swarmbuild::algorithms
