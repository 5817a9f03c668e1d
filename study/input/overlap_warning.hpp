#pragma once
// Overlaps past what a contact law models (docs/cli.md, `warnings`).
//
// A soft-sphere law describes a contact while its overlap is small beside
// the diameter; past a tenth of it the normal taken from the centres and
// the spring's linearity (or Hertz's small-strain law) no longer hold,
// though the run goes on (unstable_overlap_ratio, half a diameter, stops
// it). A run that went past a tenth says so, and `check` says before the
// run how deep an impact at the scene's fastest expected speed goes.

#include <optional>
#include <string>

#include "engine/params.hpp"

namespace pneumap {

// The overlap beyond which a run is warned about, as a fraction of d.
inline constexpr double warned_overlap_ratio = 0.1;

enum class ContactSide { pair, wall };

// Above warned_overlap_ratio: a sentence naming the overlap (ratio, of d),
// the approach speed whose undamped impact reaches it and the value of the
// law's stiffness key that would hold that impact to a tenth of d.
// expected: the ratio is expected_overlap_ratio's (said before a run).
std::optional<std::string> overlap_warning(const SceneParams& s, ContactSide side, double ratio,
                                           bool expected = false);

// The deepest overlap (of d) of a head-on impact at the laws' reference
// speed (contact.reference_speed: auto is the fastest of the gas velocity,
// a free fall along the pipe and the fastest starting particle).
double expected_overlap_ratio(const SceneParams& s, ContactSide side);

}  // namespace pneumap
