#include "swarmbuild/world/params.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cmath>
#include <limits>
#include <type_traits>
#include <vector>

#include <fmt/format.h>

#include "swarmbuild/world/faults.hpp"

namespace swarmbuild::world {

namespace {

template <class T>
constexpr ParamKind kind_of() {
  if constexpr (std::is_same_v<T, bool>)
    return ParamKind::boolean;
  else if constexpr (std::is_same_v<T, std::string>)
    return ParamKind::text;
  else if constexpr (std::is_floating_point_v<T>)
    return ParamKind::real;
  else if constexpr (std::is_unsigned_v<T>)
    return ParamKind::unsigned_integer;
  else
    return ParamKind::integer;
}

#define SWARMBUILD_STRINGIFY_VALUE(v) #v
#define SWARMBUILD_PARAM_ROW(type, member, def, lo, hi, unit, help) \
  ParamInfo{#member, kind_of<type>(), SWARMBUILD_STRINGIFY_VALUE(def), lo, hi, unit, help},
const ParamInfo kTable[] = {SWARMBUILD_RUN_PARAMETERS(SWARMBUILD_PARAM_ROW)};
#undef SWARMBUILD_PARAM_ROW

/// The index of `literal_rules`: parameters after it are canonical only when not default.
constexpr std::size_t kLastAlwaysCanonical = 12;

/// A default as users read it: the C++ literal without quotes or digit separators.
std::string clean_default(std::string_view text) {
  std::string out;
  for (const char c : text)
    if (c != '"' && c != '\'') out += c;
  return out;
}

const char* kind_name(ParamKind k) {
  switch (k) {
    case ParamKind::integer:
      return "an integer";
    case ParamKind::unsigned_integer:
      return "a non-negative integer";
    case ParamKind::real:
      return "a number";
    case ParamKind::boolean:
      return "true or false";
    case ParamKind::text:
      return "a string";
  }
  return "?";
}

std::string range_problem(const ParamInfo& info, std::string_view name, const std::string& shown) {
  return fmt::format("{}: {} is out of range {}", name, shown, info.range_text());
}

/// Reads `v` into `out` (a member of the parameter's type), checking kind and range (a number
/// without a range is any finite one), naming the parameter `name`. `table_text`: a text value
/// is checked as the table's text parameters are (world/faults.hpp's text_param_problem).
template <class T>
std::string assign(const ParamInfo& info, std::string_view name, const ParamValue& v, T& out, bool table_text) {
  if constexpr (std::is_same_v<T, bool>) {
    if (!std::holds_alternative<bool>(v)) return fmt::format("{}: expected {}", name, kind_name(info.kind));
    out = std::get<bool>(v);
  } else if constexpr (std::is_same_v<T, std::string>) {
    if (!std::holds_alternative<std::string>(v)) return fmt::format("{}: expected {}", name, kind_name(info.kind));
    if (table_text)
      if (std::string problem = text_param_problem(info.name, std::get<std::string>(v)); !problem.empty())
        return problem;
    out = std::get<std::string>(v);
  } else if constexpr (std::is_floating_point_v<T>) {
    double x = 0.0;
    if (const auto* i = std::get_if<std::int64_t>(&v))
      x = static_cast<double>(*i);
    else if (const auto* u = std::get_if<std::uint64_t>(&v))
      x = static_cast<double>(*u);
    else if (const auto* r = std::get_if<double>(&v))
      x = *r;
    else
      return fmt::format("{}: expected {}", name, kind_name(info.kind));
    if (info.ranged() ? !(x >= info.lowest && x <= info.highest) : !std::isfinite(x))
      return info.ranged() ? range_problem(info, name, fmt::format("{}", x))
                           : fmt::format("{}: expected a finite number, not {}", name, x);
    out = x;
  } else {
    // integers: exact, whatever the source's width
    bool negative = false;
    std::uint64_t magnitude = 0;
    if (const auto* i = std::get_if<std::int64_t>(&v)) {
      negative = *i < 0;
      magnitude = negative ? 0U - static_cast<std::uint64_t>(*i) : static_cast<std::uint64_t>(*i);
    } else if (const auto* u = std::get_if<std::uint64_t>(&v)) {
      magnitude = *u;
    } else if (const auto* r = std::get_if<double>(&v);
               r && std::isfinite(*r) && std::floor(*r) == *r && std::fabs(*r) < 9.007199254740992e15) {
      // a JSON or TOML writer may have put an integer as 3.0
      negative = *r < 0;
      magnitude = static_cast<std::uint64_t>(std::fabs(*r));
    } else {
      return fmt::format("{}: expected {}", name, kind_name(info.kind));
    }
    const std::string shown = fmt::format("{}{}", negative ? "-" : "", magnitude);
    const double as_double = negative ? -static_cast<double>(magnitude) : static_cast<double>(magnitude);
    // without a range, only the type's own limits
    const auto beyond = [&] {
      return info.ranged() ? range_problem(info, name, shown)
                           : fmt::format("{}: {} is beyond {}", name, shown,
                                         std::is_signed_v<T> ? "a 64-bit integer" : "a non-negative 64-bit integer");
    };
    if (info.ranged() && (as_double < info.lowest || as_double > info.highest)) return beyond();
    if (negative && !std::is_signed_v<T>) return beyond();
    if (negative && magnitude > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()) + 1U)
      return beyond();
    if (!negative && magnitude > static_cast<std::uint64_t>(std::numeric_limits<T>::max())) return beyond();
    out =
        negative ? static_cast<T>(static_cast<std::int64_t>(std::uint64_t{0} - magnitude)) : static_cast<T>(magnitude);
  }
  return {};
}

template <class T>
ParamValue value_of(const T& member) {
  if constexpr (std::is_same_v<T, bool> || std::is_same_v<T, std::string> || std::is_same_v<T, double>)
    return member;
  else if constexpr (std::is_unsigned_v<T>)
    return static_cast<std::uint64_t>(member);
  else
    return static_cast<std::int64_t>(member);
}

}  // namespace

std::string ParamInfo::option() const {
  std::string out(name);
  for (char& c : out)
    if (c == '_') c = '-';
  return fmt::format("--{}", out);
}

std::string ParamInfo::range_text() const {
  if (!ranged()) return {};
  const auto bound = [&](double x) -> std::string {
    if (kind == ParamKind::real) return fmt::format("{}", x);
    if (x >= 18446744073709551615.0) return std::to_string(std::numeric_limits<std::uint64_t>::max());
    return fmt::format("{}", static_cast<std::int64_t>(x));
  };
  return fmt::format("{}..{}", bound(lowest), bound(highest));
}

std::span<const ParamInfo> param_table() {
  static const std::array<ParamInfo, std::size(kTable)> table = [] {
    std::array<ParamInfo, std::size(kTable)> t{};
    static std::array<std::string, std::size(kTable)> defaults;
    for (std::size_t i = 0; i < t.size(); ++i) {
      t[i] = kTable[i];
      defaults[i] = clean_default(kTable[i].default_text);
      t[i].default_text = defaults[i];
    }
    return t;
  }();
  return table;
}

const ParamInfo* find_param(std::string_view name) {
  for (const ParamInfo& p : param_table())
    if (p.name == name) return &p;
  return nullptr;
}

std::string set_param(Params& p, std::string_view name, const ParamValue& v) {
  if (find_param(name) == nullptr) return fmt::format("unknown parameter '{}'", name);
  std::string problem;
  Params copy = p;
  for_each_param(copy, [&](const ParamInfo& info, auto& member) {
    if (info.name == name) problem = assign(info, info.name, v, member, true);
  });
  if (problem.empty()) p = std::move(copy);
  return problem;
}

ParamValue get_param(const Params& p, std::string_view name) {
  ParamValue out;
  for_each_param(p, [&](const ParamInfo& info, const auto& member) {
    if (info.name == name) out = value_of(member);
  });
  return out;
}

std::string check_param_value(const ParamInfo& info, std::string_view name, const ParamValue& v, ParamValue& out) {
  // each kind read into a value of its own type, then held as that alternative
  const auto read = [&](auto held) {
    std::string problem = assign(info, name, v, held, false);
    if (problem.empty()) out = std::move(held);
    return problem;
  };
  switch (info.kind) {
    case ParamKind::integer:
      return read(std::int64_t{0});
    case ParamKind::unsigned_integer:
      return read(std::uint64_t{0});
    case ParamKind::real:
      return read(0.0);
    case ParamKind::boolean:
      return read(false);
    case ParamKind::text:
      return read(std::string());
  }
  return fmt::format("{}: unknown kind", name);
}

std::string param_value_from_text(const ParamInfo& info, std::string_view name, std::string_view text,
                                  ParamValue& out) {
  const auto expected = [&] { return fmt::format("{}: expected {}, not '{}'", name, kind_name(info.kind), text); };
  ParamValue v;
  switch (info.kind) {
    case ParamKind::integer:
    case ParamKind::unsigned_integer: {
      // decimal digits with an optional '-', nothing else
      const bool negative = !text.empty() && text.front() == '-';
      std::uint64_t magnitude = 0;
      const char* first = text.data() + (negative ? 1 : 0);
      const char* last = text.data() + text.size();
      const auto [end, ec] = std::from_chars(first, last, magnitude);
      if (first == last || end != last || (ec != std::errc() && ec != std::errc::result_out_of_range))
        return expected();
      if (ec == std::errc::result_out_of_range) return fmt::format("{}: {} is beyond a 64-bit integer", name, text);
      if (!negative) {
        v = magnitude;
      } else if (magnitude > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()) + 1U) {
        return fmt::format("{}: {} is beyond a 64-bit integer", name, text);
      } else {
        v = static_cast<std::int64_t>(std::uint64_t{0} - magnitude);
      }
      break;
    }
    case ParamKind::real: {
      double x = 0.0;
      const auto [end, ec] = std::from_chars(text.data(), text.data() + text.size(), x);
      if (text.empty() || end != text.data() + text.size() || ec != std::errc() || !std::isfinite(x)) return expected();
      v = x;
      break;
    }
    case ParamKind::boolean:
      if (text != "true" && text != "false") return expected();
      v = text == "true";
      break;
    case ParamKind::text:
      v = std::string(text);
      break;
  }
  return check_param_value(info, name, v, out);
}

const ParamValue* AlgorithmParams::find(std::string_view name) const {
  const auto it = std::lower_bound(entries_.begin(), entries_.end(), name,
                                   [](const Entry& e, std::string_view n) { return e.first < n; });
  return it != entries_.end() && it->first == name ? &it->second : nullptr;
}

void AlgorithmParams::set(std::string_view name, ParamValue v) {
  const auto it = std::lower_bound(entries_.begin(), entries_.end(), name,
                                   [](const Entry& e, std::string_view n) { return e.first < n; });
  if (it != entries_.end() && it->first == name)
    it->second = std::move(v);
  else
    entries_.emplace(it, std::string(name), std::move(v));
}

void AlgorithmParams::erase(std::string_view name) {
  std::erase_if(entries_, [&](const Entry& e) { return e.first == name; });
}

std::string value_text(const ParamValue& v) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        if constexpr (std::is_same_v<T, bool>)
          return x ? "true" : "false";
        else if constexpr (std::is_same_v<T, std::string>)
          return x;
        else
          return fmt::format("{}", x);
      },
      v);
}

std::string canonical_text(const Params& p) {
  static const Params defaults{};
  std::string out;
  std::size_t i = 0;
  for_each_param(p, [&](const ParamInfo& info, const auto& member) {
    const std::size_t index = i++;
    if (info.name == "seed") return;
    const ParamValue v = value_of(member);
    if (index > kLastAlwaysCanonical && v == get_param(defaults, info.name)) return;
    out += fmt::format("{}={};", info.name, value_text(v));
  });
  // the algorithms' own parameters held (none at its default), in name order
  for (const auto& [name, v] : p.algorithm_params) out += fmt::format("{}={};", name, value_text(v));
  return out;
}

namespace {

/// Whether `text` at `at` opens an item: a name of letters, digits, '_', '-' and '.', then '='.
bool opens_item(std::string_view text, std::size_t at) {
  std::size_t end = at;
  while (end < text.size()) {
    const char c = text[end];
    if (c == '=') break;
    const bool name_char =
        (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' || c == '-' || c == '.';
    if (!name_char) return false;
    ++end;
  }
  return end > at && end < text.size();
}

}  // namespace

std::string without_params(std::string_view text, std::span<const std::string> leave_out) {
  if (leave_out.empty()) return std::string(text);
  std::string out;
  std::size_t start = 0;
  while (start < text.size()) {
    // the item runs to the ';' before the next item, or to the end
    std::size_t end = text.find(';', start);
    while (end != std::string_view::npos && end + 1 < text.size() && !opens_item(text, end + 1))
      end = text.find(';', end + 1);
    end = end == std::string_view::npos ? text.size() : end + 1;
    const std::string_view item = text.substr(start, end - start);
    const std::string_view name = item.substr(0, item.find('='));
    if (std::find(leave_out.begin(), leave_out.end(), name) == leave_out.end()) out += item;
    start = end;
  }
  return out;
}

std::string canonical_text(const Params& p, std::span<const std::string> leave_out) {
  return without_params(canonical_text(p), leave_out);
}

std::size_t edit_distance(std::string_view a, std::string_view b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t up = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0U : 1U)});
      diagonal = up;
    }
  }
  return row[b.size()];
}

}  // namespace swarmbuild::world
