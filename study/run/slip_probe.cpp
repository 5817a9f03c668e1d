#include "study/run/slip_probe.hpp"

namespace pneumap {

void SlipProbe::observe(const Simulation& sim) {
  if (sim.time() < from_) return;
  const Particles& p = sim.particles();
  sum_ += p.gas_ux[0] - p.vx[0];
  ++samples_;
}

std::vector<std::pair<std::string, double>> SlipProbe::metrics() const {
  if (samples_ == 0) return {};
  return {{"terminal_slip", sum_ / static_cast<double>(samples_)}};
}

}  // namespace pneumap
