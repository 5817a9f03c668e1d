#include "engine/contact/contact_model.hpp"

namespace pneumap {
namespace {

ContactModel select_law(const ContactLaw& law, const ContactPartners& p) {
  switch (law.model) {
    case NormalModel::hertz:
      if (law.damping_is == DampingIs::coefficient) return HertzMindlin<false>::resolve(law, p);
      return HertzMindlin<true>::resolve(law, p);
    case NormalModel::linear: break;
  }
  return LinearSpringDashpot::resolve(law, p);
}

}  // namespace

ContactModel pair_contact_model(const SceneParams& s) {
  const double m = particle_mass(s.particles), R = 0.5 * s.particles.diameter;
  return select_law(s.contact, {0.5 * m, m, 0.5 * R, &s.contact, &s.contact});
}

ContactModel wall_contact_model(const SceneParams& s) {
  const double m = particle_mass(s.particles), R = 0.5 * s.particles.diameter;
  return select_law(s.wall, {m, m, R, &s.contact, &s.wall});
}

const SurfaceCoefficients& surface_of(const ContactModel& m) {
  return std::visit([](const auto& law) -> const SurfaceCoefficients& { return law.surface; }, m);
}

NormalModel normal_model_of(const ContactModel& m) {
  return std::visit([](const auto& law) { return std::decay_t<decltype(law)>::model; }, m);
}

double elastic_energy(const ContactModel& m, double delta, double xi) {
  return std::visit([&](const auto& law) { return law.elastic_energy(delta, xi); }, m);
}

}  // namespace pneumap
