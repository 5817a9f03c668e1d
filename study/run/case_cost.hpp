#pragma once
// A case's expected run time, before it runs, for the order in which a
// sweep starts its cases: the costliest first (longest processing time
// first, Graham 1969). A sweep on k cores ends when its last case does;
// started in the study file's order, its longest case may start last and
// run alone at the end (the paper's horizontal study on 2 cores: 549 s
// against 447 s of work per core). The estimate need only rank the cases.

#include "engine/params.hpp"

namespace pneumap {

// Seconds, roughly: the DEM's particle-steps, count * duration / dt, at
// kSecondsPerParticleStep, and the gas's cell-steps at the inlet
// velocity's CFL, cells * (duration - start) * U / (fluid_cfl * cell), at
// kSecondsPerCellStep. Both from the paper's studies on one core of
// this project's 2-core machine (2026-12-17): the DEM took 24-51 ns a
// particle-step, the gas 0.66-1.95 us per cell and inlet-CFL step (the
// pore jets past the particles make 2-3x the fluid steps the inlet
// velocity alone would, each of about 5 outer iterations); 45 ns and
// 1.0 us are horizontal 30 m/s / 0.24's.
double estimated_case_seconds(const SceneParams& s);

inline constexpr double kSecondsPerParticleStep = 45e-9;
inline constexpr double kSecondsPerCellStep = 1.0e-6;

}  // namespace pneumap
