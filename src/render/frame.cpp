#include "swarmbuild/render/frame.hpp"

namespace swarmbuild::render {

std::vector<RobotMark> robot_marks(const world::World& w) {
  std::vector<RobotMark> out(w.robots.size());
  for (std::size_t i = 0; i < w.robots.size(); ++i) {
    const world::Robot& r = w.robots[i];
    // a robot is on the grid when the occupancy layer names it at its cell
    const bool on = w.has_robot(r.pos) && w.robot_at(r.pos).value == i;
    out[i] = RobotMark{r.pos, r.phase, r.carrying, on};
  }
  return out;
}

}  // namespace swarmbuild::render
