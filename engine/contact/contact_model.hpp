#pragma once
// A scene's contact laws, resolved once when the run is built.
//
// The normal laws are small types with one interface (linear_spring.hpp,
// hertz_mindlin.hpp): resolve(law, partners), at(delta) -> ContactState,
// normal_stiffness, elastic_energy, peak_overlap, impact(speed), and their
// contact-onset exponents. The kernels are templates over the law
// (kernels.hpp), so the choice costs nothing per pair; a ContactModel holds
// whichever law the scene chose, for the code that runs once (selection,
// figures, energies).
//
// A new normal law: its header here (with describes(), which picks it from
// the scene's block), an alternative below, its kernel tables
// (kernels_<law>.cpp), its model name (engine/params.hpp, engine/names.hpp)
// and its keys in the scene reader; stability, energies and the onset
// correction follow from its interface.

#include <string_view>
#include <variant>

#include "engine/contact/hertz_mindlin.hpp"
#include "engine/contact/linear_spring.hpp"
#include "engine/params.hpp"

namespace pneumap {

using ContactModel = std::variant<LinearSpringDashpot, HertzMindlin<true>, HertzMindlin<false>>;

// Particle-particle and particle-wall laws of a scene.
ContactModel pair_contact_model(const SceneParams& s);
ContactModel wall_contact_model(const SceneParams& s);

const SurfaceCoefficients& surface_of(const ContactModel& m);
NormalModel normal_model_of(const ContactModel& m);
double elastic_energy(const ContactModel& m, double delta, double xi);
// The scene key that sets the law's normal stiffness (its block's).
std::string_view stiffness_key_of(const ContactModel& m);

// What explains an overlap of `peak` (m): the approach speed whose impact
// (damped, as the law is) reaches it, and the value of the law's stiffness
// key (`law`: the block it was resolved from) that would hold that impact
// to `held` at the same damping ratio.
struct OverlapExplained {
  double speed;             // m/s
  double stiffness;         // the key's value now
  double stiffness_to_hold; // the value that would hold it to `held`
  std::string_view key, unit;
};
OverlapExplained explain_overlap(const ContactModel& m, const ContactLaw& law, double peak, double held);

}  // namespace pneumap
