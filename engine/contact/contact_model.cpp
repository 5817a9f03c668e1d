#include "engine/contact/contact_model.hpp"

namespace pneumap {
namespace {

// The first alternative of ContactModel that describes the block.
template <std::size_t K = 0>
ContactModel select_law(const ContactLaw& law, const ContactPartners& p) {
  using Law = std::variant_alternative_t<K, ContactModel>;
  if constexpr (K + 1 < std::variant_size_v<ContactModel>)
    if (!Law::describes(law)) return select_law<K + 1>(law, p);
  return Law::resolve(law, p);
}

}  // namespace

// A particle's share of 1/m_t: 1/m + R^2/I.
double tangential_compliance(const SceneParams& s) {
  const double R = 0.5 * s.particles.diameter;
  return 1.0 / particle_mass(s.particles) + R * R / particle_inertia(s.particles);
}

ContactModel pair_contact_model(const SceneParams& s) {
  const double m = particle_mass(s.particles), R = 0.5 * s.particles.diameter;
  return select_law(s.contact, {0.5 * m, 0.5 / tangential_compliance(s), m, 0.5 * R, &s.contact, &s.contact});
}

ContactModel wall_contact_model(const SceneParams& s) {
  const double m = particle_mass(s.particles), R = 0.5 * s.particles.diameter;
  return select_law(s.wall, {m, 1.0 / tangential_compliance(s), m, R, &s.contact, &s.wall});
}

const SurfaceCoefficients& surface_of(const ContactModel& m) {
  return std::visit([](const auto& law) -> const SurfaceCoefficients& { return law.surface; }, m);
}

NormalModel normal_model_of(const ContactModel& m) {
  return std::visit([](const auto& law) { return std::decay_t<decltype(law)>::model; }, m);
}

std::string_view stiffness_key_of(const ContactModel& m) {
  return std::visit([](const auto& law) { return std::decay_t<decltype(law)>::stiffness_key; }, m);
}

OverlapExplained explain_overlap(const ContactModel& m, const ContactLaw& law, double peak, double held) {
  return std::visit(
      [&](const auto& l) {
        using Law = std::decay_t<decltype(l)>;
        const double now = Law::stiffness_of(law);
        return OverlapExplained{l.speed_for_peak(peak), now, now * l.stiffening_to_hold(peak, held), Law::stiffness_key,
                                Law::stiffness_unit};
      },
      m);
}

double elastic_energy(const ContactModel& m, double delta, double xi) {
  return std::visit([&](const auto& law) { return law.elastic_energy(delta, xi); }, m);
}

}  // namespace pneumap
