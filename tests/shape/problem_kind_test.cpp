// Each problem says what kind it is, so shape-mending code need not parse messages.

#include <gtest/gtest.h>

#include "swarmbuild/io/shape_file.hpp"
#include "swarmbuild/shape/validate.hpp"

namespace swarmbuild::shape {
namespace {

std::vector<Problem::Kind> kinds(const char* grid) {
  std::vector<Problem::Kind> out;
  for (const Problem& p : validate(io::parse_text_grid(grid, "t").shape)) out.push_back(p.kind);
  return out;
}

TEST(ProblemKind, NamesHolesGapsAndDisconnection) {
  EXPECT_EQ(kinds("#####\n#...#\n#...#\n#...#\n##M##\n"), std::vector<Problem::Kind>{Problem::Kind::hole});
  EXPECT_EQ(kinds("#.#\n#M#\n"), std::vector<Problem::Kind>{Problem::Kind::gap});
  EXPECT_EQ(kinds("M...#\n"), std::vector<Problem::Kind>{Problem::Kind::disconnected});
  EXPECT_TRUE(kinds("M#\n##\n").empty());
}

}  // namespace
}  // namespace swarmbuild::shape
