#pragma once
// The Cluster of cluster.hpp over MPI (OpenMPI from Debian; docs/cluster.md). Only the program
// links it (the swarmbuild_mpi library), and only when CMake found MPI.

#include <memory>
#include <string>

#include "cluster.hpp"

namespace swarmbuild::app::mpi {

/// Initialises MPI (as a one-rank job when no launcher started the process) and returns the
/// job's Cluster, which finalises MPI when destroyed; null with `error` set when it cannot.
[[nodiscard]] std::unique_ptr<Cluster> start_cluster(std::string& error);

}  // namespace swarmbuild::app::mpi
