#include "study/input/overlap_warning.hpp"

#include <variant>

#include <fmt/format.h>

#include "engine/contact/contact_model.hpp"
#include "study/input/yaml_input.hpp"

namespace pneumap {

namespace {

struct Side {
  ContactModel model;
  const ContactLaw& law;
  const char* block;  // the scene block of its keys
  const char* where;
};

Side side_of(const SceneParams& s, ContactSide side) {
  if (side == ContactSide::pair) return {pair_contact_model(s), s.contact, "contact", "between particles"};
  return {wall_contact_model(s), s.wall, "wall", "at a wall"};
}

}  // namespace

std::optional<std::string> overlap_warning(const SceneParams& s, ContactSide side, double ratio, bool expected) {
  if (!(ratio > warned_overlap_ratio)) return std::nullopt;
  const Side c = side_of(s, side);
  const double d = s.particles.diameter;
  const OverlapExplained e = explain_overlap(c.model, c.law, ratio * d, warned_overlap_ratio * d);
  const std::string what =
      expected ? fmt::format("an impact at {} m/s {} would overlap {} d with {}.{} = {} {}", num(e.speed),
                             c.where, num(ratio), c.block, e.key, num(e.stiffness), e.unit)
               : fmt::format("the largest overlap {} was {} d; a head-on impact at {} m/s reaches it with {}.{} = {} {}",
                             c.where, num(ratio), num(e.speed), c.block, e.key, num(e.stiffness), e.unit);
  return fmt::format("{}, past the {} d a contact law describes; {}.{} = {} {} would hold that impact to {} d", what,
                     num(warned_overlap_ratio), c.block, e.key, num(e.stiffness_to_hold), e.unit,
                     num(warned_overlap_ratio));
}

double expected_overlap_ratio(const SceneParams& s, ContactSide side) {
  const Side c = side_of(s, side);
  const double speed = c.law.reference_speed;
  return std::visit([&](const auto& law) { return law.impact(speed).peak_overlap; }, c.model) / s.particles.diameter;
}

}  // namespace pneumap
