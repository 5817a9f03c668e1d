#pragma once
// The words for the scene's choices (docs/scene.md), beside their enums in
// engine/params.hpp: the scene reader accepts exactly these, and every
// output writes them.

#include "engine/name_table.hpp"
#include "engine/params.hpp"

namespace pneumap {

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
inline constexpr NameTable<DashpotVelocity, 2> dashpot_velocity_names = {
    {{"central", DashpotVelocity::central}, {"drift", DashpotVelocity::drift}}};
inline constexpr NameTable<GasAlgorithm, 2> gas_algorithm_names = {
    {{"piso", GasAlgorithm::piso}, {"simple", GasAlgorithm::simple}}};
inline constexpr NameTable<GasTimeScheme, 2> gas_time_scheme_names = {
    {{"euler", GasTimeScheme::euler}, {"bdf2", GasTimeScheme::bdf2}}};
inline constexpr NameTable<GasConvection, 2> gas_convection_names = {
    {{"upwind", GasConvection::upwind}, {"limited_linear", GasConvection::limited_linear}}};
inline constexpr NameTable<InitKind, 5> init_names = {{{"block", InitKind::block},
                                                      {"random", InitKind::random},
                                                      {"poured", InitKind::poured},
                                                      {"list", InitKind::list},
                                                      {"file", InitKind::file}}};

}  // namespace pneumap
