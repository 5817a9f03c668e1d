#include "study/input/scene_file.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "study/input/scene_reader.hpp"
#include "study/output/frames_file.hpp"

namespace pneumap {

namespace fs = std::filesystem;

// The parts of a scene, in the order their values depend on each other.
SceneParams SceneReader::read(const YAML::Node& root) {
  SceneParams s;
  if (!root.IsDefined() || root.IsNull()) {
    errors_.push_back({file_, 0, "", "the scene is empty"});
    throw SceneInputError(errors_);
  }
  const Section top = section(&root, "", root, root_keys);
  if (!root.IsMap()) throw SceneInputError(errors_);  // nothing else can be read
  read_text(top, "name", s.name);
  const Section pipe = child(top, "pipe", pipe_keys);
  const Section particles = child(top, "particles", particle_keys);
  const Section contact = child(top, "contact", contact_keys);
  const Section wall = child(top, "wall", wall_keys);
  const Section gas = child(top, "gas", gas_keys);
  const Section time = child(top, "time", time_keys);
  const Section output = child(top, "output", output_keys);

  read_pipe(pipe, s);
  read_particles(particles, s);
  s.pipe.thickness = read_auto(pipe, "thickness", Range::positive).value_or(s.particles.diameter);
  read_contact_laws(contact, wall, s);
  read_gravity(top, s);
  read_gas(gas, s);
  // "closed while t < gas.start" has nothing to wait for without gas.
  if (!s.gas.enabled && s.pipe.ends == Ends::closed_until_gas) s.pipe.ends = Ends::closed;
  const std::optional<double> dt = read_time(time, s);
  read_output(output, s);

  check_sizes(particles, gas, s);
  read_initial_rows(particles, s);
  resolve_count(particles, s);
  check_initial_placement(particles, s);
  resolve_reference_speed(s);
  resolve_dt(particles, contact, wall, time, dt, s);

  if (errors_.empty()) return s;
  // Cross-checks run after the plain reads; listing in file order reads
  // better. Errors in other files (a frames file) come after the scene's.
  std::stable_sort(errors_.begin(), errors_.end(), [this](const InputError& a, const InputError& b) {
    return std::pair(a.file != file_, a.line) < std::pair(b.file != file_, b.line);
  });
  throw SceneInputError(errors_);
}

// ---------------------------------------------------------------------------
// Public entry points

SceneParams scene_from_yaml(const YAML::Node& root, const std::string& file, const std::string& base_dir) {
  return SceneReader(file, base_dir).read(root);
}

SceneParams load_scene(const std::string& path) {
  const auto fail = [&](int line, std::string message) {
    return SceneInputError({InputError{path, line, "", std::move(message)}});
  };
  std::error_code ec;
  if (!fs::exists(path, ec)) throw fail(0, "no such scene file");
  if (fs::is_directory(path, ec)) throw fail(0, "is a folder, not a scene file");
  std::ifstream in(path);
  if (!in) throw fail(0, "cannot read the scene file");
  std::stringstream text;
  text << in.rdbuf();
  return scene_from_yaml(parse_yaml(path, text.str()), path, fs::path(path).parent_path().string());
}

std::vector<ParticleInit> read_last_frame(const std::string& path) {
  std::vector<InputError> errors;
  const std::vector<FrameRow> rows = read_last_frame_rows(path, errors);
  if (!errors.empty()) throw SceneInputError(std::move(errors));
  std::vector<ParticleInit> particles;
  particles.reserve(rows.size());
  for (const FrameRow& row : rows) particles.push_back(row.p);
  return particles;
}

}  // namespace pneumap
