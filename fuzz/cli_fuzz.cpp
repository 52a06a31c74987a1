// libFuzzer entry point for the command line (docs/cli.md): the input is split at NUL bytes into
// the arguments after the program name, parsed by the program's own Cli (apps/swarmbuild/cli.hpp)
// with every option's validator, and the command parsed gets the checks it makes before it reads
// or writes a file. Nothing is run: no simulation, no file written, no process started. A parse
// error must be one line; anything else (a crash, a sanitizer report, an exception other than
// CLI11's) is a bug.
//   build-fuzz/bin/cli_fuzz -max_total_time=60 -rss_limit_mb=4096 -malloc_limit_mb=4096 \
//     build-fuzz/corpus/cli fuzz/corpus/cli

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string>
#include <string_view>
#include <vector>

#include "cli.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // argv: the program name, then one argument per NUL-separated piece (at most 64)
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> args = {"swarmbuild"};
  for (std::size_t at = 0; at < bytes.size() && args.size() <= 64;) {
    const std::size_t end = std::min(bytes.find('\0', at), bytes.size());
    args.emplace_back(bytes.substr(at, end - at));
    at = end + 1;
  }
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const int argc = static_cast<int>(args.size());

  swarmbuild::app::Cli cli;
  try {
    cli.app().parse(argc, argv.data());
  } catch (const CLI::Success&) {
    return 0;  // --help or --version: the program prints and stops
  } catch (const CLI::ParseError& e) {
    const std::string line = cli.error_line(e, argc, argv.data());
    if (line.empty()) std::abort();
    return 0;
  }
  // what the command refuses before it touches a file is one message
  (void)cli.check_without_files();
  return 0;
}
