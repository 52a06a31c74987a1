#pragma once
/// \file
/// The browser replay: one self-contained HTML file (no network, no server) with the viewer and
/// the trace embedded as base64. The viewer also opens trace files itself (button or drop).

#include <string>
#include <string_view>

namespace swarmbuild::render {

/// Options the viewer starts with.
struct HtmlOptions {
  /// Show block side states (Fig. 6) from the start.
  bool side_states = false;
};

/// The replay page for `trace_bytes` (as written by encode_trace); empty bytes give a viewer
/// that waits for a trace file to be opened.
[[nodiscard]] std::string replay_html(std::string_view trace_bytes, const HtmlOptions& options = {});

/// Standard base64 of `bytes` (RFC 4648, with padding).
[[nodiscard]] std::string base64(std::string_view bytes);

}  // namespace swarmbuild::render
