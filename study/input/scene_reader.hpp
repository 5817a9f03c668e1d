#pragma once
// The scene reader (scene_file.hpp's implementation), shared by the files
// that make it up: scene_keys.cpp (the keys of each block and their plain
// reads), scene_resolve.cpp (the cross-checks and everything `auto`:
// particle count, placement, reference speed, dt) and scene_file.cpp (the
// order of the reads, and the public entry points).

#include <optional>
#include <string>
#include <vector>

#include "engine/params.hpp"
#include "engine/stability.hpp"
#include "study/input/yaml_input.hpp"

namespace pneumap {

extern const KeyList root_keys;
extern const KeyList pipe_keys;
extern const KeyList particle_keys;
extern const KeyList contact_keys;
extern const KeyList wall_keys;
// The keys only one normal law reads (the others refuse them).
extern const KeyList linear_only_keys;
extern const KeyList hertz_only_keys;
extern const KeyList gas_keys;
extern const KeyList time_keys;
extern const KeyList output_keys;

// The blocks of the root and the keys each may hold, for scene_file_keys():
// the tables above, so a key added to one is listed without more work.
extern const std::vector<std::pair<std::string_view, const KeyList*>> block_keys;

class SceneReader : public YamlReader {
 public:
  SceneReader(std::string file, std::string base_dir) : YamlReader(std::move(file)), base_dir_(std::move(base_dir)) {}

  SceneParams read(const YAML::Node& root);

 private:
  using YamlReader::read;  // the value reads, beside read(root) above
  // The parts of a scene, in the order their values depend on each other.
  void read_pipe(const Section& pipe, SceneParams& s);
  void read_particles(const Section& particles, SceneParams& s);
  void read_contact_laws(const Section& contact, const Section& wall, SceneParams& s);
  void resolve_reference_speed(SceneParams& s);
  void read_gravity(const Section& root, SceneParams& s);
  void read_gas(const Section& gas, SceneParams& s);
  void read_lift(const Section& gas, LiftModels& lift);
  std::optional<double> read_time(const Section& time, SceneParams& s);
  void read_output(const Section& output, SceneParams& s);

  void check_sizes(const Section& particles, const Section& gas, const SceneParams& s);
  void read_initial_rows(const Section& particles, SceneParams& s);
  void read_list(const YAML::Node& list, SceneParams& s);
  void read_frames_file(const Section& particles, const YAML::Node& file, SceneParams& s);
  void resolve_count(const Section& particles, SceneParams& s);
  void check_initial_placement(const Section& particles, SceneParams& s);
  void resolve_dt(const Section& particles, const Section& contact, const Section& wall, const Section& time,
                  std::optional<double> dt, SceneParams& s);
  bool check_time_scales(const Section& particles, const Section& contact, const Section& wall,
                         const StabilityFigures& f, const SceneParams& s);

  std::string base_dir_;
  // Where each particle of a list or file came from, for placement
  // messages: a list row by its position (1-based), a file row by its id.
  struct RowSource {
    int line;
    std::string name;
  };
  std::vector<RowSource> particle_rows_;
  std::string particle_file_;  // init: file, the resolved path
  // contact.reference_speed and the wall's as given (nullopt: auto).
  std::optional<double> reference_speed_given_[2];
};

}  // namespace pneumap
