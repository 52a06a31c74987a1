// swarmbuild: the command-line front end. Thin by design: it parses arguments, builds a
// scenario through sim/scenarios.hpp, runs it, and writes what was asked for (cli.hpp holds
// the commands and their options).

#include <cstdio>
#include <optional>
#include <string>

#include "cli.hpp"
#include "swarmbuild/output/files.hpp"
#include "validators.hpp"
#ifdef SWARMBUILD_WITH_MPI
#include "mpi/mpi_cluster.hpp"
#endif

namespace {

/// `status`, unless what went to standard output did not all arrive (a full disk, a closed
/// pipe): then one error line and status 2, for help and version too.
int checked_exit(int status) {
  std::string why;
  if (!swarmbuild::output::flush_stdout(why)) {
    std::fprintf(stderr, "error: standard output: cannot write: %s\n", why.c_str());
    return 2;
  }
  return status;
}

}  // namespace

int main(int argc, char** argv) {
  // a signal removes the temporaries of outputs not yet in place (docs/decisions/0007-output-transactions.md)
  swarmbuild::output::install_signal_cleanup();
  // plug-ins first, before any thread starts: the commands and their checks see their algorithms
  if (const std::string problem = swarmbuild::app::load_command_line_plugins(argc, argv); !problem.empty())
    return checked_exit(swarmbuild::app::fail(problem));
  swarmbuild::app::Cli cli;
#ifdef SWARMBUILD_WITH_MPI
  cli.set_cluster_factory(&swarmbuild::app::mpi::start_cluster);
#endif
  if (const std::optional<int> done = cli.parse(argc, argv)) return checked_exit(*done);
  return checked_exit(cli.run());
}
