// Resolving a scene: the cross-checks between blocks, the particles (a
// list, a frames file, or a count from the loading; their placement), the
// contact laws' reference speed and dt: auto.

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <set>

#include <unistd.h>

#include "engine/gas/gas_solver.hpp"
#include "engine/initial.hpp"
#include "engine/stability.hpp"
#include "study/input/check_report.hpp"
#include "study/input/scene_reader.hpp"
#include "study/output/frames_file.hpp"

namespace pneumap {

namespace fs = std::filesystem;

// GasSolver's smallest grid, each way.
constexpr long min_gas_cells = 2;

void SceneReader::check_sizes(const Section& particles, const Section& gas, const SceneParams& s) {
  if (clean({"particles.diameter", "pipe.diameter"}) && s.particles.diameter >= s.pipe.diameter)
    error(particles.node_or_block("diameter"), "particles.diameter",
          fmt::format("the particle diameter {} m is not smaller than the pipe diameter {} m",
                      num(s.particles.diameter), num(s.pipe.diameter)));
  if (!s.gas.enabled || !clean({"gas.cell", "pipe.length", "pipe.diameter"})) return;
  for (const auto& [name, size] :
       {std::pair{"pipe.length", s.pipe.length}, std::pair{"pipe.diameter", s.pipe.diameter}}) {
    const double cells = size / s.gas.cell;
    if (!is_whole(cells))
      error(gas.node_or_block("cell"), "gas.cell",
            fmt::format("cell {} m does not divide {} {} m into whole cells ({} cells)", num(s.gas.cell), name,
                        num(size), num(cells)));
    // The gas solver needs a neighbour cell each way (a pressure gradient
    // across, a face between two cells along); one cell would pass check
    // and then fail the run with no line to point at.
    else if (std::lround(cells) < min_gas_cells)
      error(gas.node_or_block("cell"), "gas.cell",
            fmt::format("cell {} m gives {} cell(s) over {} {} m; the gas grid needs at least {} each way",
                        num(s.gas.cell), std::lround(cells), name, num(size), min_gas_cells));
  }
  if (!clean({"gas.cell"})) return;
  // The grid must fit the solver's int indices and this machine's memory.
  GasGrid grid;
  const double nx = std::round(s.pipe.length / s.gas.cell), ny = std::round(s.pipe.diameter / s.gas.cell);
  const bool indexable = (nx + 1) * (ny + 1) < 2147483647.0;  // every face an int index
  const double memory = static_cast<double>(sysconf(_SC_PHYS_PAGES)) * static_cast<double>(sysconf(_SC_PAGE_SIZE));
  if (indexable) {
    grid.nx = static_cast<int>(nx);
    grid.ny = static_cast<int>(ny);
  }
  const double needed = indexable ? GasSolver::memory_bytes(grid) : std::numeric_limits<double>::infinity();
  if (!indexable || (memory > 0 && needed > memory))
    error(gas.node_or_block("cell"), "gas.cell",
          fmt::format("cell {} m gives {} x {} gas cells, which need about {} GB where this machine has {} GB "
                      "(and at most 2^31 faces); use a larger cell",
                      num(s.gas.cell), num(nx), num(ny), num(needed / 1e9), num(memory / 1e9)));
}

// particles.list or particles.file, whichever init names, into s.particles.list.
void SceneReader::read_initial_rows(const Section& particles, SceneParams& s) {
  const YAML::Node* list = particles.find("list");
  const YAML::Node* file = particles.find("file");
  // A list or file that init does not use would be silently ignored.
  if (list && s.particles.init != InitKind::list)
    error(*list, "particles.list", "particles.list is given but init is not list");
  if (file && s.particles.init != InitKind::file)
    error(*file, "particles.file", "particles.file is given but init is not file");
  if (s.particles.init == InitKind::list) {
    if (list) read_list(*list, s);
    else error(particles.node_or_block("init"), "particles.list", "init: list needs particles.list");
  } else if (s.particles.init == InitKind::file) {
    if (file) read_frames_file(particles, *file, s);
    else error(particles.node_or_block("init"), "particles.file", "init: file needs particles.file");
  }
}

void SceneReader::read_list(const YAML::Node& list, SceneParams& s) {
  if (!list.IsSequence()) {
    error(list, "particles.list", fmt::format("expected a list of rows [x, y, vx, vy, omega], got {}",
                                              describe(list)));
    return;
  }
  for (std::size_t i = 0; i < list.size(); ++i) {
    const YAML::Node row = list[i];
    if (!row.IsSequence() || row.size() < 2 || row.size() > 5) {
      error(row, "particles.list",
            fmt::format("row {}: expected [x, y, vx, vy, omega] (2 to 5 numbers), got {}", i + 1,
                        row.IsSequence() ? fmt::format("{} numbers", row.size()) : describe(row)));
      continue;
    }
    double values[5] = {0, 0, 0, 0, 0};
    bool ok = true;
    for (std::size_t c = 0; c < row.size(); ++c) {
      const auto v = to_number(row[c], "particles.list", Range::any);
      ok = ok && v.has_value();
      if (v) values[c] = *v;
    }
    if (!ok) continue;
    s.particles.list.push_back({values[0], values[1], values[2], values[3], values[4]});
    particle_rows_.push_back({line_of(row), fmt::format("row {}", i + 1)});
  }
  if (list.size() == 0) error(list, "particles.list", "the list is empty");
}

void SceneReader::read_frames_file(const Section& particles, const YAML::Node& file, SceneParams& s) {
  std::string name;
  if (!read_text(particles, "file", name)) return;
  const fs::path path = fs::path(name).is_absolute() || base_dir_.empty() ? fs::path(name)
                                                                          : fs::path(base_dir_) / name;
  particle_file_ = path.string();
  s.particles.file = particle_file_;
  if (!fs::is_regular_file(path)) {
    error(file, "particles.file",
          fmt::format("cannot read the frames file '{}' (looked for {}; relative paths start at the scene "
                      "file's folder)", name, particle_file_));
    return;
  }
  std::vector<InputError> file_errors;
  const std::vector<FrameRow> rows = read_last_frame_rows(particle_file_, file_errors);
  for (InputError& e : file_errors) {
    e.key = "particles.file";
    errors_.push_back(std::move(e));
  }
  if (!file_errors.empty()) return;
  for (const FrameRow& row : rows) {
    s.particles.list.push_back(row.p);
    particle_rows_.push_back({row.line, fmt::format("particle id {}", row.id)});
  }
}

// count and loading -> s.particles.count; for list and file the rows decide.
void SceneReader::resolve_count(const Section& particles, SceneParams& s) {
  ParticleParams& p = s.particles;
  const YAML::Node* count_node = particles.find("count");
  const YAML::Node* loading_node = particles.find("loading");
  int count = 0;
  double loading = 0;
  const bool has_count = read_count(particles, "count", count);
  const bool has_loading = read(particles, "loading", loading, Range::unit_interval);
  if (count_node && loading_node) {
    error(*loading_node, "particles.loading", "give particles.count or particles.loading, not both");
    return;
  }
  if (!clean({"particles.count", "particles.loading"})) return;
  // The count a loading stands for needs a valid geometry to compute.
  if (has_loading && !clean({"pipe", "particles.diameter"})) return;
  if (has_loading) {
    count = count_of_loading(s, loading);
    if (count < 1) {
      error(*loading_node, "particles.loading",
            fmt::format("loading {} is less than one particle in this pipe", num(loading)));
      return;
    }
  }

  const bool from_rows = p.init == InitKind::list || p.init == InitKind::file;
  if (!from_rows) {
    if (!has_count && !has_loading)
      error(particles.at, "particles.count", "give particles.count or particles.loading");
    p.count = count;
    return;
  }
  if (!clean({"particles.list", "particles.file", "particles.init"})) return;
  const int rows = static_cast<int>(p.list.size());
  if ((has_count || has_loading) && count != rows)
    error(has_count ? *count_node : *loading_node, has_count ? "particles.count" : "particles.loading",
          fmt::format("{} gives {} particles but particles.{} has {} rows", has_count ? "count" : "loading",
                      count, p.init == InitKind::list ? "list" : "file", rows));
  p.count = rows;
}

void SceneReader::check_initial_placement(const Section& particles, SceneParams& s) {
  if (!clean({"pipe", "particles.diameter", "particles.init"})) return;
  if (s.particles.init == InitKind::block || s.particles.init == InitKind::random || s.particles.init == InitKind::poured) {
    if (!clean({"particles"})) return;
    try {
      (void)place_particles(s);
    } catch (const PlacementError& e) {
      error(particles.node_or_block("init"), "particles.init", e.what());
    }
    return;
  }
  const bool from_list = s.particles.init == InitKind::list;
  const std::string key = from_list ? "particles.list" : "particles.file";
  const std::string& where = from_list ? file_ : particle_file_;
  const auto valid = [&](int i) { return i >= 0 && i < static_cast<int>(particle_rows_.size()); };
  std::set<std::pair<int, int>> pairs_seen;  // report each overlapping pair once
  // Rows that failed to parse are already reported and left out; the rest are still checked.
  for (const PlacementProblem& pr : check_placement(s, s.particles.list)) {
    if (!valid(pr.index)) {  // not expected from the engine; report rather than index out of range
      errors_.push_back({where, 0, key, pr.message});
      continue;
    }
    const RowSource& row = particle_rows_[pr.index];
    if (!valid(pr.other)) {
      errors_.push_back({where, row.line, key, fmt::format("{}: {}", row.name, pr.message)});
      continue;
    }
    if (!pairs_seen.insert(std::minmax(pr.index, pr.other)).second) continue;
    // The engine's message counts rows its own way; the rows and lines named
    // here are the ones the user edits.
    const RowSource& other = particle_rows_[pr.other];
    errors_.push_back(
        {where, row.line, key, fmt::format("{} overlaps {} (line {})", row.name, other.name, other.line)});
  }
}

// The figures every dt is measured against must be numbers. A particle
// whose mass leaves a double's range, or a contact whose frequency
// sqrt(stiffness / m_eff), damping ratio or step limit does, has no
// collision time to step: refused at the key that takes it there.
bool SceneReader::check_time_scales(const Section& particles, const Section& contact, const Section& wall,
                                    const StabilityFigures& f, const SceneParams& s) {
  const auto finite_positive = [](double x) { return x > 0 && std::isfinite(x); };
  const double m = particle_mass(s.particles);
  if (!finite_positive(m)) {
    const double d = s.particles.diameter;
    const bool size = !finite_positive(d * d * d);
    error(particles.node_or_block(size ? "diameter" : "density"), size ? "particles.diameter" : "particles.density",
          fmt::format("the particle mass rho pi d^3 / 6 = {} kg (d {} m, rho {} kg/m^3) is outside a double's range: "
                      "it must be a positive finite number",
                      num(m), num(d), num(s.particles.density)));
    return false;
  }
  bool ok = true;
  const auto law = [&](const char* block, const Section& sec, const ContactModel& model, const ContactTimes& t,
                       const char* what) {
    if (!ok) return;
    const bool frequency = finite_positive(t.omega_0) && finite_positive(t.collision_time);
    const bool damping = std::isfinite(t.damping_ratio);
    if (frequency && damping && finite_positive(t.critical_dt)) return;
    const std::string_view stiffness = stiffness_key_of(model);
    const std::string_view name = !frequency ? stiffness : !damping ? "damping" : "tangential_stiffness";
    // The wall's law takes the contact block's values unless it gives its own.
    const Section& at = sec.find(name) || &sec == &contact ? sec : contact;
    error(at.node_or_block(name), fmt::format("{}.{}", &at == &contact ? "contact" : block, name),
          fmt::format("the {} law's frequency sqrt(stiffness / m_eff) = {} rad/s, damping ratio {}, collision time {} s "
                      "and step limit {} s (particle mass {} kg) must all be positive finite numbers",
                      what, num(t.omega_0), num(t.damping_ratio), num(t.collision_time), num(t.critical_dt), num(m)));
    ok = false;
  };
  law("contact", contact, pair_contact_model(s), f.pair, "particle-particle");
  law("wall", wall, wall_contact_model(s), f.wall, "particle-wall");
  if (ok && !finite_positive(f.critical_dt)) {
    error(contact.node_or_block("tangential_stiffness"), "contact.tangential_stiffness",
          fmt::format("the step limit of a close-packed bed, {} s (set by the {}), must be a positive finite number",
                      num(f.critical_dt), f.limiting_mode));
    ok = false;
  }
  return ok;
}

void SceneReader::resolve_dt(const Section& particles, const Section& contact, const Section& wall,
                             const Section& time, std::optional<double> dt, SceneParams& s) {
  if (!clean({"particles.diameter", "particles.density", "contact", "wall", "time.dt"})) return;
  const StabilityFigures f = stability_figures(s);
  if (!check_time_scales(particles, contact, wall, f, s)) return;
  s.time.dt_was_auto = !dt.has_value();
  if (!dt) {
    // The largest dt <= the recommended one that fits a whole number of
    // times into a fixed fluid_dt (gas scenes: DEM sub-steps land on fluid
    // steps) or else into output.every (frames land on their times; with
    // fluid_dt: auto a fluid step is a whole number of DEM steps anyway).
    const bool fixed_fluid_dt = s.gas.enabled && !s.time.fluid_dt_auto;
    s.time.dt = f.recommended_dt;
    if (fixed_fluid_dt && clean({"time.fluid_dt"}))
      s.time.dt = s.time.fluid_dt / std::ceil(s.time.fluid_dt / f.recommended_dt);
    else if (!fixed_fluid_dt && clean({"output.every"}))
      s.time.dt = s.output.every / std::ceil(s.output.every / f.recommended_dt);
  } else {
    s.time.dt = *dt;
    if (*dt > f.critical_dt && !s.time.run_above_critical_dt) {
      error(time.node_or_block("dt"), "time.dt",
            fmt::format("dt {} s is above the stability limit {} s of the contact law, set by the {} "
                        "(collision time {} s); use dt: auto or a dt below the limit (or, to test the instability checks, "
                        "time.run_above_critical_dt: true)",
                        num(*dt), num_limit(f.critical_dt), f.limiting_mode, num(f.limiting_collision_time)));
      return;
    }
  }
  // A run counts its steps, and its time is that count times dt: beyond
  // 2^53 steps neither is exact (and no run of that many finishes).
  const double steps = s.time.duration / s.time.dt;
  if (clean({"time.duration", "output.every"}) && !(steps <= most_steps)) {
    error(time.node_or_block("duration"), "time.duration",
          fmt::format("duration {} s is {} steps of dt {} s ({}): a run can take at most 2^53 = {} steps; shorten "
                      "time.duration or lengthen dt",
                      num(s.time.duration), num(steps), num(s.time.dt), dt_reason(s, f), num(most_steps)));
    return;
  }
  // Without gas, or with fluid_dt: auto, no fixed fluid_dt is held against dt.
  if (!s.gas.enabled || s.time.fluid_dt_auto || !clean({"time.fluid_dt"})) return;
  const double substeps = s.time.fluid_dt / s.time.dt;
  if (s.time.fluid_dt < s.time.dt)
    error(time.node_or_block("fluid_dt"), "time.fluid_dt",
          fmt::format("fluid_dt {} s is smaller than dt {} s", num(s.time.fluid_dt), num(s.time.dt)));
  else if (!is_whole(substeps))
    error(time.node_or_block("dt"), "time.dt",
          fmt::format("fluid_dt {} s is not a whole multiple of dt {} s ({} sub-steps); try dt = {} s",
                      num(s.time.fluid_dt), num(s.time.dt), num(substeps),
                      num(s.time.fluid_dt / std::ceil(substeps))));
}

// auto: the fastest impact the scene is likely to see: the gas velocity,
// a free fall along the pipe, the fastest particle at the start; 1 m/s when
// nothing moves.
void SceneReader::resolve_reference_speed(SceneParams& s) {
  double fastest = std::sqrt(2.0 * std::hypot(s.gravity[0], s.gravity[1]) * s.pipe.length);
  if (s.gas.enabled) fastest = std::max(fastest, s.gas.velocity);
  for (const ParticleInit& p : s.particles.list) fastest = std::max(fastest, std::hypot(p.vx, p.vy));
  if (!(fastest > 0)) fastest = 1.0;
  s.contact.reference_speed = reference_speed_given_[0].value_or(fastest);
  s.wall.reference_speed = reference_speed_given_[1].value_or(fastest);
}

}  // namespace pneumap
