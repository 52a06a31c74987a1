#include "swarmbuild/algorithms/inert.hpp"

namespace swarmbuild::algorithms::inert {

Decision decide(const LocalView& view, Dir heading, Memory& memory) {
  const Corner corner = corner_at(view, heading);
  // attach at a right corner, or at a left corner that follows a left corner
  const bool site = corner == Corner::right || (corner == Corner::left && memory.passed_left_corner);
  if (site && !view.here_fenced_out()) return Decision::attach;
  // otherwise remember passing a left corner and keep following the perimeter
  if (corner == Corner::left) memory.passed_left_corner = true;
  return Decision::move;
}

}  // namespace swarmbuild::algorithms::inert
