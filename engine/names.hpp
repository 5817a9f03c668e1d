#pragma once
// The words for the scene's choices (spec/scene.md), beside their enums in
// engine/params.hpp: the scene reader accepts exactly these, and every
// output writes them.

#include <array>
#include <string_view>
#include <utility>

#include "params.hpp"

namespace pneumap {

template <class E, std::size_t N>
using NameTable = std::array<std::pair<std::string_view, E>, N>;

inline constexpr NameTable<Orientation, 2> orientation_names = {
    {{"vertical", Orientation::vertical}, {"horizontal", Orientation::horizontal}}};
inline constexpr NameTable<Ends, 3> ends_names = {
    {{"closed", Ends::closed}, {"periodic", Ends::periodic}, {"closed_until_gas", Ends::closed_until_gas}}};
inline constexpr NameTable<NormalModel, 2> normal_model_names = {
    {{"linear", NormalModel::linear}, {"hertz", NormalModel::hertz}}};
inline constexpr NameTable<DampingIs, 4> damping_is_names = {{{"ratio", DampingIs::ratio},
                                                             {"coefficient", DampingIs::coefficient},
                                                             {"restitution", DampingIs::restitution},
                                                             {"tsuji", DampingIs::tsuji}}};
inline constexpr NameTable<Integrator, 2> integrator_names = {
    {{"verlet", Integrator::verlet}, {"velocity_verlet", Integrator::velocity_verlet}}};
inline constexpr NameTable<InitKind, 4> init_names = {
    {{"block", InitKind::block}, {"random", InitKind::random}, {"list", InitKind::list}, {"file", InitKind::file}}};

template <class E, std::size_t N>
constexpr std::string_view name_of(const NameTable<E, N>& table, E value) {
  for (const auto& [text, v] : table)
    if (v == value) return text;
  return "?";
}

}  // namespace pneumap
