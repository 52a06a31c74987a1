#include "validators.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include <fmt/format.h>

#include "swarmbuild/output/text.hpp"

namespace swarmbuild::app {

CLI::Validator decimal_u64() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        if (text.empty()) return "expected a decimal number in 0..18446744073709551615, not an empty string";
        for (const char c : text)
          if (c < '0' || c > '9') return "expected a decimal number in 0..18446744073709551615, not '" + text + "'";
        std::uint64_t v = 0;
        const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), v);
        if (ec != std::errc() || end != text.data() + text.size())
          return "'" + text + "' is out of range 0..18446744073709551615";
        return {};
      },
      "UINT64", "decimal_u64");
}

CLI::Validator finite_range(double lo, double hi) {
  return CLI::Validator(
      [lo, hi](std::string& text) -> std::string {
        const char* begin = text.c_str();
        char* end = nullptr;
        const double v = std::strtod(begin, &end);
        if (text.empty() || end != begin + text.size()) return "expected a number, not '" + text + "'";
        if (!std::isfinite(v)) return "expected a finite number, not '" + text + "'";
        if (v < lo || v > hi) return fmt::format("{} is out of range {}..{}", text, lo, hi);
        return {};
      },
      fmt::format("FLOAT in [{} - {}]", lo, hi), "finite_range");
}

CLI::Validator non_empty() {
  return CLI::Validator(
      [](std::string& text) -> std::string { return text.empty() ? "expected a name, not an empty string" : ""; }, "",
      "non_empty");
}

int fail(const std::string& message) {
  std::fprintf(stderr, "error: %s\n", output::one_line(message).c_str());
  return 2;
}

}  // namespace swarmbuild::app
