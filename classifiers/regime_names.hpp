#pragma once
// The words for flow regimes (docs/cli.md, "Regime names"): exactly these,
// everywhere: database, JSON, plots, study files' expect rows.

#include <algorithm>
#include <array>
#include <string_view>

namespace pneumap {

// Vertical pipes: dispersed, plug; horizontal: homogeneous, stratified,
// dunes, slug; and what a classifier answers when its evidence is too weak.
inline constexpr std::array<std::string_view, 7> regime_names = {"dispersed", "plug",  "homogeneous", "stratified",
                                                                 "dunes",     "slug",  "unclassified"};

inline bool is_regime_name(std::string_view name) {
  return std::find(regime_names.begin(), regime_names.end(), name) != regime_names.end();
}

}  // namespace pneumap
