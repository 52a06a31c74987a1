#include "cluster.hpp"

#include <algorithm>
#include <cstdlib>
#include <string>

namespace swarmbuild::app {

namespace {

const char* env(const char* name) {
  const char* v = std::getenv(name);
  return v != nullptr && *v != '\0' ? v : nullptr;
}

}  // namespace

bool started_by_mpi_launcher() {
  return env("OMPI_COMM_WORLD_SIZE") != nullptr || env("PMI_SIZE") != nullptr || env("PMIX_RANK") != nullptr;
}

int launcher_rank() {
  for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMI_RANK", "PMIX_RANK"})
    if (const char* v = env(name)) return std::atoi(v);
  return 0;
}

int launcher_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE"})
    if (const char* v = env(name)) return std::max(1, std::atoi(v));
  return 1;
}

std::string no_mpi_message(const std::string& what) {
  return what +
         ": this swarmbuild was built without MPI; install OpenMPI (scripts/install-deps.sh, or apt-get install "
         "libopenmpi-dev openmpi-bin) and configure the build again (cmake finds it; -DSWARMBUILD_MPI=ON), or run "
         "without mpirun (--shard I/K and swarmbuild merge split a sweep without MPI; docs/cluster.md)";
}

}  // namespace swarmbuild::app
