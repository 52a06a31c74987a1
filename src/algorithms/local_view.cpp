#include "swarmbuild/algorithms/local_view.hpp"

namespace swarmbuild::algorithms::detail {

void add_fence(const world::Scenario& sc, Cell p, LocalView& v) {
  for (int oy = -1; oy <= 1; ++oy)
    for (int ox = -1; ox <= 1; ++ox)
      if (!sc.target.contains(Cell{p.x + ox, p.y + oy})) v.set_fenced_out(ox, oy);
}

}  // namespace swarmbuild::algorithms::detail
