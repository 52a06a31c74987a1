#pragma once
/// \file
/// Messages that quote what a user wrote (a file name, a config value) stay one line: every
/// control character is written as \n, \t or \xHH. The CLI's `error:` line and every error a
/// config loader throws go through it, so no input can split a report across lines.

#include <string>
#include <string_view>

namespace swarmbuild::output {

/// `text` with '\n' as "\n", '\t' as "\t" and every other control character (and DEL) as "\xHH".
[[nodiscard]] std::string one_line(std::string_view text);

}  // namespace swarmbuild::output
