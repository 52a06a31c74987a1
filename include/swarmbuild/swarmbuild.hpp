#pragma once
/// \file
/// The umbrella header of swarmbuild::core: the simulator (lattice -> shape -> world ->
/// algorithms -> sim). Its headers need only the standard library. The higher layers have their
/// own headers: swarmbuild/experiments/*.hpp, swarmbuild/io/*.hpp, swarmbuild/render/*.hpp.

#include "swarmbuild/algorithms/algorithm.hpp"
#include "swarmbuild/algorithms/baseline.hpp"
#include "swarmbuild/algorithms/communicative.hpp"
#include "swarmbuild/algorithms/engine.hpp"
#include "swarmbuild/algorithms/inert.hpp"
#include "swarmbuild/algorithms/local_view.hpp"
#include "swarmbuild/algorithms/parameters.hpp"
#include "swarmbuild/algorithms/perimeter.hpp"
#include "swarmbuild/algorithms/registry.hpp"
#include "swarmbuild/lattice/cell.hpp"
#include "swarmbuild/lattice/grid.hpp"
#include "swarmbuild/output/files.hpp"
#include "swarmbuild/shape/shape.hpp"
#include "swarmbuild/shape/validate.hpp"
#include "swarmbuild/sim/observer.hpp"
#include "swarmbuild/sim/random_shape.hpp"
#include "swarmbuild/sim/scenarios.hpp"
#include "swarmbuild/sim/step.hpp"
#include "swarmbuild/version.hpp"
#include "swarmbuild/world/ids.hpp"
#include "swarmbuild/world/observer.hpp"
#include "swarmbuild/world/params.hpp"
#include "swarmbuild/world/physics.hpp"
#include "swarmbuild/world/rng.hpp"
#include "swarmbuild/world/scenario.hpp"
#include "swarmbuild/world/world.hpp"
