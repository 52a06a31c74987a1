// swarmbuild: the command-line front end. Thin by design: it parses arguments, builds a
// scenario through sim/scenarios.hpp, runs it, and writes what was asked for (cli.hpp holds
// the commands and their options).

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <optional>

#include "cli.hpp"
#ifdef SWARMBUILD_WITH_MPI
#include "mpi/mpi_cluster.hpp"
#endif

int main(int argc, char** argv) {
  swarmbuild::app::Cli cli;
#ifdef SWARMBUILD_WITH_MPI
  cli.set_cluster_factory(&swarmbuild::app::mpi::start_cluster);
#endif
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
