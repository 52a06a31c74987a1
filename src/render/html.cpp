#include "swarmbuild/render/html.hpp"

#include <nlohmann/json.hpp>
#include <stdexcept>

namespace swarmbuild::render {

namespace detail {
extern const std::string_view kViewerHtml;  // src/render/viewer.html, compiled in by src/CMakeLists.txt
}  // namespace detail

namespace {

constexpr std::string_view kTraceSlot = "__SWARMBUILD_TRACE__";
constexpr std::string_view kOptionsSlot = "__SWARMBUILD_OPTIONS__";

void fill_slot(std::string& page, std::string_view slot, std::string_view value) {
  const std::size_t at = page.find(slot);
  if (at == std::string::npos) throw std::logic_error("viewer.html lacks " + std::string(slot));
  page.replace(at, slot.size(), value);
}

}  // namespace

std::string base64(std::string_view bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  std::size_t i = 0;
  for (; i + 2 < bytes.size(); i += 3) {
    const auto v = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i]) << 16 |
                                              static_cast<unsigned char>(bytes[i + 1]) << 8 |
                                              static_cast<unsigned char>(bytes[i + 2]));
    out += kAlphabet[(v >> 18) & 63U];
    out += kAlphabet[(v >> 12) & 63U];
    out += kAlphabet[(v >> 6) & 63U];
    out += kAlphabet[v & 63U];
  }
  if (i < bytes.size()) {
    const bool two = i + 1 < bytes.size();
    const auto v = static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[i]) << 16 |
                                              (two ? static_cast<unsigned char>(bytes[i + 1]) << 8 : 0));
    out += kAlphabet[(v >> 18) & 63U];
    out += kAlphabet[(v >> 12) & 63U];
    out += two ? kAlphabet[(v >> 6) & 63U] : '=';
    out += '=';
  }
  return out;
}

std::string replay_html(std::string_view trace_bytes, const HtmlOptions& options) {
  std::string page(detail::kViewerHtml);
  // options first: the trace's base64 cannot contain the options slot, but keep the order safe
  fill_slot(page, kOptionsSlot, nlohmann::json{{"side_states", options.side_states}}.dump());
  fill_slot(page, kTraceSlot, base64(trace_bytes));
  return page;
}

}  // namespace swarmbuild::render
