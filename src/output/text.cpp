#include "swarmbuild/output/text.hpp"

#include <cstdio>

namespace swarmbuild::output {

std::string one_line(std::string_view text) {
  std::string line;
  line.reserve(text.size());
  for (const char c : text) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '\n') {
      line += "\\n";
    } else if (c == '\t') {
      line += "\\t";
    } else if (u < 0x20 || u == 0x7f) {
      char hex[5];
      std::snprintf(hex, sizeof hex, "\\x%02x", static_cast<unsigned>(u));
      line += hex;
    } else {
      line += c;
    }
  }
  return line;
}

}  // namespace swarmbuild::output
