#include "validators.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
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

namespace {

/// The text of a whole number in decimal, leading zeros dropped ("007" -> "7", "-0" -> "0"), or
/// the problem with it.
std::string decimal_integer(std::string& text, bool is_signed) {
  const auto refuse = [&] {
    return fmt::format("expected a decimal number ({}), not '{}'",
                       is_signed ? "digits, a '-' first for a negative one" : "digits only", text);
  };
  const bool negative = is_signed && !text.empty() && text.front() == '-';
  const std::size_t first = negative ? 1 : 0;
  if (first == text.size()) return refuse();
  for (std::size_t i = first; i < text.size(); ++i)
    if (text[i] < '0' || text[i] > '9') return refuse();
  // CLI11 converts with base 0: without the zeros "021" is 21, not 17
  const std::size_t digit = std::min(text.find_first_not_of('0', first), text.size() - 1);
  const std::string digits = text.substr(digit);
  text = negative && digits != "0" ? "-" + digits : digits;
  return {};
}

/// The problem with a floating option's text, or "" when it is a finite decimal number.
std::string finite_decimal(const std::string& text) {
  const char* begin = text.c_str();
  char* end = nullptr;
  const double v = std::strtod(begin, &end);
  if (text.empty() || end != begin + text.size() || text.find_first_of("xX") != std::string::npos ||
      std::isspace(static_cast<unsigned char>(text.front())) != 0)
    return "expected a decimal number, not '" + text + "'";
  if (!std::isfinite(v)) return "expected a finite number, not '" + text + "'";
  return {};
}

/// `path` made absolute, without `..`, its links followed as far as it exists.
std::filesystem::path resolved(const std::string& path) {
  std::error_code ec;
  const std::filesystem::path plain = std::filesystem::absolute(path, ec).lexically_normal();
  std::filesystem::path real = std::filesystem::weakly_canonical(plain, ec);
  return ec ? plain : real;
}

}  // namespace

std::string output_overwrites_input(const std::vector<std::pair<std::string, std::string>>& outputs,
                                    const std::vector<std::pair<std::string, std::string>>& inputs) {
  for (const auto& [option, out] : outputs) {
    if (out.empty() || out == "-") continue;
    const std::filesystem::path out_real = resolved(out);
    for (const auto& [input, in] : inputs) {
      if (in.empty() || in == "-") continue;
      std::error_code ec;
      if (resolved(in) == out_real || std::filesystem::equivalent(in, out, ec))
        return fmt::format("{}: {} is the file {} reads ({}); an output may not overwrite an input", option, out, input,
                           in);
    }
  }
  return {};
}

void check_every_value(CLI::App& app) {
  for (CLI::Option* opt : app.get_options()) {
    // a flag has no value; an option's type name starts with its C++ type's (CLI11's own names)
    if (opt->get_expected_max() == 0) continue;
    const std::string type = opt->get_type_name();
    const std::string base = type.substr(0, type.find(':'));
    if (base == "INT" || base == "UINT") {
      const bool is_signed = base == "INT";
      opt->transform(CLI::Validator([is_signed](std::string& text) { return decimal_integer(text, is_signed); }, "",
                                    "decimal integer"));
    } else if (base == "FLOAT") {
      opt->transform(CLI::Validator([](std::string& text) { return finite_decimal(text); }, "", "finite number"));
    }
    // first of all: the value is not the option after this one (a positional takes one only
    // after "--", which says it is meant)
    if (opt->nonpositional())
      opt->transform(CLI::Validator(
          [](std::string& text) -> std::string {
            if (text.rfind("--", 0) != 0) return {};
            return "expected a value, not the option '" + text + "' (for a file of that name write ./" + text + ")";
          },
          "", "not an option"));
  }
  for (CLI::App* sub : app.get_subcommands({})) check_every_value(*sub);
}

int fail(const std::string& message) {
  std::fprintf(stderr, "error: %s\n", output::one_line(message).c_str());
  return 2;
}

}  // namespace swarmbuild::app
