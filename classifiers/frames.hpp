#pragma once
// What the classifiers see: recorded frames (positions and velocities at
// one time, as in frames.csv) and the pipe they were recorded in. Nothing
// here knows of the engine, so frames from any source can be classified.

#include <string>
#include <vector>

namespace pneumap {

struct ParticleRecord {
  long long id = 0;
  double x = 0, y = 0;    // m: x along the axis in [0, length), y across in [0, diameter]
  double vx = 0, vy = 0;  // m/s
};

struct Frame {
  double t = 0;  // s
  std::vector<ParticleRecord> particles;
};

// Filled from the scene (study/run/classify_frames.cpp, pipe_geometry): it
// has no defaults of its own, the pipe's defaults live in engine/params.hpp.
struct PipeGeometry {
  bool horizontal = true;         // gravity -y (horizontal) or -x (vertical)
  double length = 0;              // m
  double diameter = 0;            // m, walls at y = 0 and y = diameter
  double particle_diameter = 0;   // m
  bool periodic = true;           // x = length meets x = 0 (conveying); false: end walls
};

// Why a particle cannot be in this pipe ("" when it can): a centre outside
// 0 <= x <= length, 0 <= y <= diameter, or a non-finite value.
std::string outside_pipe(const ParticleRecord& p, const PipeGeometry& pipe);

}  // namespace pneumap
