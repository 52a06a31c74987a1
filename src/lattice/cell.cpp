#include "swarmbuild/lattice/cell.hpp"

#include <fmt/format.h>

namespace swarmbuild::lattice {

const char* to_string(Dir d) {
  switch (d) {
    case Dir::east:
      return "east";
    case Dir::north:
      return "north";
    case Dir::west:
      return "west";
    case Dir::south:
      return "south";
  }
  return "?";
}

std::string to_string(Cell c) { return fmt::format("({}, {})", c.x, c.y); }

}  // namespace swarmbuild::lattice
