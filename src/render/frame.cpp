#include "swarmbuild/render/frame.hpp"

namespace swarmbuild::render {

std::vector<RobotMark> robot_marks(const world::World& w) {
  std::vector<RobotMark> out(w.robots.size());
  for (std::size_t i = 0; i < w.robots.size(); ++i) {
    const world::Robot& r = w.robots[i];
    out[i] = RobotMark{r.pos, r.phase, r.carrying, r.on_grid};
  }
  return out;
}

}  // namespace swarmbuild::render
