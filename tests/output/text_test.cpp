#include "swarmbuild/output/text.hpp"

#include <string>

#include <gtest/gtest.h>

namespace swarmbuild {
namespace {

TEST(OneLine, ControlCharactersAreWrittenAsEscapes) {
  EXPECT_EQ(output::one_line("plain text, ü"), "plain text, ü");
  EXPECT_EQ(output::one_line("a\nb\tc"), "a\\nb\\tc");
  EXPECT_EQ(output::one_line(std::string("\x1b[2J\r\x7f", 6)), "\\x1b[2J\\x0d\\x7f");
  EXPECT_EQ(output::one_line(std::string(1, '\0')), "\\x00");
  // already escaped text is left as it is, so escaping twice changes nothing
  EXPECT_EQ(output::one_line(output::one_line("x\ny")), "x\\ny");
}

}  // namespace
}  // namespace swarmbuild
