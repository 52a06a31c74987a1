#include "swarmbuild/algorithms/engine.hpp"

namespace swarmbuild::algorithms {

void Algorithm::step(const Scenario& sc, World& w, std::span<world::Observer* const> observers) const {
  engine_step<Algorithm>(*this, sc, w, observers);
}

}  // namespace swarmbuild::algorithms
