// swarmbuild: the command-line front end. Thin by design: it parses arguments, builds a
// scenario through sim/scenarios.hpp, runs it, and writes what was asked for (cli.hpp holds
// the commands and their options).

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <optional>

#include "cli.hpp"

int main(int argc, char** argv) {
  swarmbuild::app::Cli cli;
  if (const std::optional<int> done = cli.parse(argc, argv)) return *done;
  const int status = cli.run();
  // what went to standard output through stdio must have arrived too
  std::cout.flush();
  if (std::fflush(stdout) != 0 || std::ferror(stdout) != 0 || std::cout.fail()) {
    std::fprintf(stderr, "error: standard output: cannot write: %s\n", std::strerror(errno));
    return 2;
  }
  return status;
}
