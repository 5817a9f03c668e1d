#include "study/run/sim_run.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

#include "engine/names.hpp"
#include "engine/simulation.hpp"
#include "engine/stability.hpp"
#include "study/input/overlap_warning.hpp"
#include "study/output/frame_writers.hpp"
#include "study/output/json_writer.hpp"
#include "pneumap/version.hpp"
#include "study/run/progress.hpp"
#include "study/run/checkpoint_file.hpp"
#include "study/run/classify_frames.hpp"
#include "study/run/impact_probe.hpp"
#include "study/run/slip_probe.hpp"

namespace pneumap {
namespace {

// The walls' mean axial force on the particles over the pressure window,
// per cross-section (Pa; GasWatch::window_wall_impulse): the drop's
// balance needs it beside the bed's weight.
double wall_stress_window(const SceneParams& s, const Simulation& sim) {
  return sim.gas_watch().window_wall_force() / (s.pipe.diameter * s.pipe.thickness);
}

// Energy is conserved only without dashpots, friction and rolling
// resistance; only then is its drift a figure of merit.
bool conservative(const SceneParams& s) {
  auto lossless = [](const ContactLaw& c) {
    const bool elastic = c.damping_is == DampingIs::restitution ? c.damping == 1 : c.damping == 0;
    return elastic && c.friction == 0 && c.cohesion == 0 && c.rolling_friction == 0;
  };
  return lossless(s.contact) && lossless(s.wall) && !s.gas.enabled;
}

using Figures = std::vector<std::pair<std::string, double>>;

// What the run went past without stopping.
std::vector<std::string> run_warnings(const SceneParams& s, const Simulation& sim) {
  std::vector<std::string> w;
  for (const auto& [side, ratio] : {std::pair{ContactSide::pair, sim.watch().max_pair_overlap_ratio},
                                    std::pair{ContactSide::wall, sim.watch().max_wall_overlap_ratio}})
    if (std::optional<std::string> o = overlap_warning(s, side, ratio)) w.push_back(std::move(*o));
  return w;
}

void write_summary(const std::string& path, const SceneParams& s, const Simulation& sim, const StabilityFigures& fig,
                   double wall_seconds, double energy_drift, const char* status, double restarted_from,
                   const std::optional<Classification>& c,
                   const std::pair<std::string, Figures>& probe, const std::vector<std::string>& warnings) {
  const double particle_steps = static_cast<double>(sim.size()) * static_cast<double>(sim.steps());
  JsonWriter j;
  j.begin_object();
  j.field("name", s.name);
  // A run stopped from outside wrote no result: its status says so
  // (stopped: by SIGTERM, cancelled: by Ctrl-C; both left a checkpoint).
  j.field("status", status);
  if (std::string(status) == "stopped" || std::string(status) == "cancelled") {
    j.field("stopped_at", sim.time());
    j.field("checkpoint", std::string("checkpoint.bin"));
  }
  // A restarted run: the checkpoint's time it went on from (s).
  if (restarted_from >= 0) j.field("restarted_from", restarted_from);
  if (sim.watch().unstable) {
    j.field("reason", sim.watch().reason);
    j.field("unstable_time", sim.watch().unstable_time);
  }
  j.begin_array("warnings");
  for (const std::string& w : warnings) j.value(w);
  j.end_array();
  j.field("particles", static_cast<long>(sim.size()));
  j.field("loading", loading_of_count(s, static_cast<int>(sim.size())));
  j.field("dt", sim.dt());
  // With fluid_dt: auto, the mean fluid step (the gas object has its range).
  const GasWatch& gw = sim.gas_watch();
  j.field("fluid_dt", s.time.fluid_dt_auto && gw.fluid_steps > 0 ? gw.fluid_time / gw.fluid_steps : s.time.fluid_dt);
  j.field("steps", sim.steps());
  j.field("simulated_seconds", sim.time());
  j.field("wall_seconds", wall_seconds);
  j.field("particle_steps_per_second", wall_seconds > 0 ? particle_steps / wall_seconds : 0.0);
  j.field("ns_per_particle_step", particle_steps > 0 ? 1e9 * wall_seconds / particle_steps : 0.0);
  j.field("wall_seconds_per_simulated_second", sim.time() > 0 ? wall_seconds / sim.time() : 0.0);
  j.field("threads", static_cast<long>(sim.threads()));
  j.begin_array("stages");
  for (const auto& st : sim.stages()) j.value(st);
  j.end_array();
  // The models the run was built with, by their scene names.
  j.begin_object("models");
  j.field("contact", std::string(name_of(normal_model_names, normal_model_of(sim.contact().pair))));
  j.field("wall", std::string(name_of(normal_model_names, normal_model_of(sim.contact().wall))));
  j.field("wall_roughness", s.wall_roughness);  // deg, 0: smooth
  if (const Coupling* c = sim.coupling()) {
    j.field("drag", std::string(c->drag_law_name()));
    j.field("porosity", std::string(c->porosity_kernel_name()));
    j.field("drag_exchange", std::string(name_of(drag_exchange_names, s.gas.drag_exchange)));
    j.field("porosity_time", std::string(name_of(porosity_time_names, s.gas.porosity_time)));
    j.field("drag_reaction", std::string(name_of(drag_reaction_names, s.gas.drag_reaction)));
    j.field("porosity_3d", std::string(name_of(porosity_3d_names, s.gas.porosity_3d)));
    j.field("gas_algorithm", std::string(name_of(gas_algorithm_names, s.gas.algorithm)));
    j.field("gas_time_scheme", std::string(name_of(gas_time_scheme_names, s.gas.time_scheme)));
    j.field("gas_convection", std::string(name_of(gas_convection_names, s.gas.convection)));
    if (s.gas.outer_correctors > 0)
      j.field("gas_outer_correctors", s.gas.outer_correctors);
    else
      j.field("gas_outer_correctors", std::string("auto"));
    j.begin_array("lift");
    if (s.gas.lift.magnus) j.value(std::string("magnus"));
    if (s.gas.lift.saffman_mei) j.value(std::string("saffman_mei"));
    j.end_array();
    j.field("fluid_torque", s.gas.lift.fluid_torque);
  }
  j.end_object();
  j.field("integrator", std::string(name_of(integrator_names, s.time.integrator)));
  j.field("dashpot_velocity", std::string(name_of(dashpot_velocity_names, s.time.dashpot_velocity)));
  j.begin_object("stability");
  j.field("collision_time", fig.collision_time);
  j.field("collision_time_wall", fig.wall.collision_time);
  j.field("critical_dt", fig.critical_dt);
  j.field("dt_over_collision_time", sim.dt() / fig.collision_time);
  j.field("max_overlap_ratio", sim.watch().max_overlap_ratio);
  if (sim.gas()) j.field("max_cfl", sim.gas_watch().max_cfl);
  else j.null_field("max_cfl");
  if (sim.gas()) {
    const GasWatch& g = sim.gas_watch();
    j.field("max_simple_iterations", g.max_simple_iterations);
    j.field("max_mass_residual", g.max_mass_residual);
    j.field("max_momentum_residual", g.max_momentum_residual);
    j.field("max_continuity_ratio", g.max_continuity_ratio);
    // The drop one fluid step gives strays from the mean by this much
    // (docs/cli.md): a figure of the coupling's noise, not of the flow.
    j.field("pressure_drop_mean", g.pressure_drop_mean());
    j.field("pressure_noise", g.pressure_noise());
  }
  if (std::isfinite(energy_drift)) j.field("energy_drift", energy_drift);
  else j.null_field("energy_drift");
  j.end_object();
  j.field("kinetic_energy", sim.kinetic_energy());
  if (sim.gas()) {
    const GasWatch& g = sim.gas_watch();
    j.begin_object("gas");
    j.field("fluid_steps", g.fluid_steps);
    j.field("fluid_dt_auto", s.time.fluid_dt_auto);
    if (s.time.fluid_dt_auto) j.field("fluid_cfl", s.time.fluid_cfl);
    j.field("fluid_dt_min", g.min_fluid_dt);
    j.field("fluid_dt_max", g.max_fluid_dt);
    j.field("simple_iterations_mean",
            g.fluid_steps > 0 ? static_cast<double>(g.simple_iterations) / g.fluid_steps : 0.0);
    j.field("roundoff_steps", g.roundoff_steps);
    // How the steps started and how often the pressure correction was
    // factorised anew (engine/gas/gas_solver.cpp, steps 1, 1b and 3c).
    j.field("unextrapolated_starts", sim.gas()->unextrapolated_starts());
    j.field("predicted_starts", sim.gas()->predicted_starts());
    j.field("factorisations", sim.gas()->factorisations());
    j.field("wall_seconds", g.wall_seconds);
    j.field("wall_share", wall_seconds > 0 ? g.wall_seconds / wall_seconds : 0.0);
    j.field("pressure_drop_mean", g.pressure_drop_mean());
    j.field("pressure_noise", g.pressure_noise());
    const double mean = g.pressure_drop_mean();
    if (mean != 0) j.field("pressure_noise_ratio", g.pressure_noise() / std::abs(mean));
    else j.null_field("pressure_noise_ratio");
    j.field("pressure_window_start", g.window_from);
    j.field("pressure_drop_window_mean", g.window_pressure_drop_mean());
    j.field("pressure_drop_window_steady", sim.steady_pressure_drop_window());
    j.field("pressure_gradient_interior_window", sim.interior_pressure_gradient_window());
    j.field("pressure_noise_window", g.window_pressure_noise());
    j.field("wall_stress_window", wall_stress_window(s, sim));
    j.field("drag_imbalance_window", sim.gas_watch().window_drag_imbalance());
    j.end_object();
  }
  j.field("neighbour_rebuilds", sim.neighbour_rebuilds());
  if (!probe.second.empty()) {
    j.begin_object(probe.first.c_str());
    for (const auto& [name, value] : probe.second) j.field(name.c_str(), value);
    j.end_object();
  }
  if (c) {
    j.field("regime", c->regime);
    j.begin_object("classification");
    j.field("classifier", classifier_name);
    j.field("classifier_version", classifier_version);
    j.field("confidence", c->confidence);
    j.field("frames", c->frames);
    j.field("window_start", c->window_start);
    j.field("window_end", c->window_end);
    j.field("reason", c->reason);
    j.end_object();
  }
  j.field("engine_version", engine_version);
  j.end_object();
  std::ofstream f(path);
  f << j.str();
  if (!f) throw std::runtime_error("cannot write " + path);
}

// What the run loop carries from frame to frame beside the simulation:
// its part of a checkpoint.
struct RunLoop {
  long frame = 1;                // the next frame's number (frame 0 is t = 0)
  double next_frame = 0;         // s
  double next_checkpoint = 0;    // s (infinity: none by time)
  double drop_integral = 0, drop_time = 0;  // the gas watch's sums at the last frame
  long drop_steps = 0;
  double e0 = 0;                 // J, the energy at t = 0 (conservative scenes)
  double wall_before = 0;        // s of wall time of the run's parts before this one
  std::int64_t frames_bytes = 0, gas_bytes = 0;  // what frames.csv and gas.csv held
  std::vector<SeriesPoint> series;

  void checkpoint(StateArchive& a) {
    a.section("run");
    a.io(frame), a.io(next_frame), a.io(next_checkpoint), a.io(drop_integral), a.io(drop_time), a.io(drop_steps);
    a.io(e0), a.io(wall_before), a.io(frames_bytes), a.io(gas_bytes);
    std::uint64_t n = series.size();
    a.io(n);
    if (a.loading()) series.resize(n);
    for (SeriesPoint& p : series) a.io(p.name), a.io(p.t), a.io(p.value);
  }
};

// A restart into another folder takes the outputs so far with it.
void copy_outputs(const std::filesystem::path& from, const std::filesystem::path& to) {
  namespace fs = std::filesystem;
  if (fs::equivalent(from, to)) return;
  for (const char* name : {"frames.csv", "gas.csv", "particles.pvd", "gas.pvd"})
    if (fs::exists(from / name)) fs::copy_file(from / name, to / name, fs::copy_options::overwrite_existing);
  if (fs::exists(from / "vtk"))
    fs::copy(from / "vtk", to / "vtk", fs::copy_options::recursive | fs::copy_options::overwrite_existing);
}

}  // namespace

SimResult run_scene(const SceneParams& s, const std::vector<ParticleInit>& particles, const SimOptions& opt) {
  namespace fs = std::filesystem;
  fs::create_directories(opt.out_dir);
  const fs::path out(opt.out_dir);
  const StabilityFigures fig = stability_figures(s);
  Simulation sim(s, particles);
  sim.set_threads(opt.threads);
  // The pressure drop's window: the classification window where there is
  // one, else from the gas start.
  sim.set_pressure_window(opt.classify_from.value_or(s.gas.start));

  // A restart reads the loop's part first: the output files go on from it.
  RunLoop loop;
  std::optional<StateArchive> restored;
  if (!opt.restart_dir.empty()) {
    restored = read_checkpoint(opt.restart_dir, opt.scene_text);
    loop.checkpoint(*restored);
    copy_outputs(opt.restart_dir, out);
  }
  const bool restart = restored.has_value();

  std::unique_ptr<FramesCsvWriter> frames;
  std::unique_ptr<GasCsvWriter> gas_csv;
  std::unique_ptr<VtkWriter> vtk;
  if (s.output.frames)
    frames = restart ? std::make_unique<FramesCsvWriter>((out / "frames.csv").string(), loop.frames_bytes)
                     : std::make_unique<FramesCsvWriter>((out / "frames.csv").string());
  if (s.output.gas && sim.gas())
    gas_csv = restart ? std::make_unique<GasCsvWriter>((out / "gas.csv").string(), loop.gas_bytes)
                      : std::make_unique<GasCsvWriter>((out / "gas.csv").string());
  if (s.output.vtk) vtk = std::make_unique<VtkWriter>(opt.out_dir, 0.5 * s.particles.diameter);
  std::optional<RegimeClassifier> classifier;
  if (opt.classify_from) classifier.emplace(pipe_geometry(s));
  Frame seen;  // what the classifier sees of a recorded frame
  auto record = [&] {
    const bool classify = classifier && sim.time() >= *opt.classify_from - 0.5 * sim.dt();
    {
      const auto snap = sim.snapshot();
      double vx = 0;
      for (const ParticleView& p : snap) vx += p.vx;
      loop.series.push_back({"mean_solids_velocity", sim.time(), snap.empty() ? 0.0 : vx / snap.size()});
      // The pressure drop: its time mean over the fluid steps since the last frame.
      if (sim.gas() && sim.gas_watch().fluid_steps > loop.drop_steps) {
        const GasWatch& g = sim.gas_watch();
        loop.series.push_back({"pressure_drop", sim.time(),
                               (g.pressure_drop_integral - loop.drop_integral) / (g.fluid_time - loop.drop_time)});
        loop.drop_integral = g.pressure_drop_integral;
        loop.drop_time = g.fluid_time;
        loop.drop_steps = g.fluid_steps;
      }
      if (frames) frames->write(sim.time(), snap);
      if (vtk) vtk->write(sim.time(), snap);
      if (classify) {
        seen.t = sim.time();
        seen.particles.clear();
        for (const ParticleView& p : snap) seen.particles.push_back({p.id, p.x, p.y, p.vx, p.vy});
        classifier->add(seen);
      }
    }
    if (sim.gas() && (gas_csv || vtk)) {
      const auto eps = sim.porosity_field();
      if (gas_csv) gas_csv->write(sim.time(), *sim.gas(), eps);
      if (vtk) vtk->write_gas(sim.time(), *sim.gas(), eps);
    }
  };

  std::optional<ImpactProbe> impact_probe;
  std::optional<SlipProbe> slip_probe;
  if (ImpactProbe::applies(s)) impact_probe.emplace(s, sim);
  if (SlipProbe::applies(s)) slip_probe.emplace(s);
  // A probe reads the state after every step; other runs step from frame to frame.
  const auto advance = [&](double target) {
    if (!impact_probe && !slip_probe) return sim.advance_to(target);
    while (sim.time() < target - 0.5 * sim.dt()) {
      if (!sim.advance_to(sim.time() + 0.5 * sim.dt())) return false;
      if (impact_probe) impact_probe->observe(sim);
      if (slip_probe) slip_probe->observe(sim);
    }
    return true;
  };
  // The state beyond the loop's, in one order for writing and reading.
  const auto state = [&](StateArchive& a) {
    sim.checkpoint(a);
    bool have[4] = {classifier.has_value(), impact_probe.has_value(), slip_probe.has_value(), vtk != nullptr};
    for (bool& h : have) a.io(h);
    double from = opt.classify_from.value_or(-1.0);  // the classifier's window: its frames so far are of it
    a.io(from);
    if (a.loading() && (have[0] != classifier.has_value() || have[3] != (vtk != nullptr) ||
                        from != opt.classify_from.value_or(-1.0)))
      throw CheckpointError("the checkpoint was written with other outputs or another classification window");
    if (classifier) classifier->checkpoint(a);
    if (impact_probe) impact_probe->checkpoint(a);
    if (slip_probe) slip_probe->checkpoint(a);
    if (vtk) vtk->checkpoint(a);
  };

  const auto t0 = std::chrono::steady_clock::now();
  const auto wall_now = [&] {
    return loop.wall_before + std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  };
  const auto save = [&] {
    if (opt.scene_text.empty()) return;
    if (frames) loop.frames_bytes = frames->size();
    if (gas_csv) loop.gas_bytes = gas_csv->size();
    const double wall_before = loop.wall_before;
    loop.wall_before = wall_now();
    StateArchive a = StateArchive::writer();
    loop.checkpoint(a);
    state(a);
    loop.wall_before = wall_before;
    write_checkpoint(opt.out_dir, opt.scene_text, sim.time(), a);
  };

  const bool lossless = conservative(s);
  const double duration = s.time.duration, every = s.output.every;
  if (restart) {
    state(*restored);
    restored->expect_end();
  } else {
    loop.e0 = lossless ? sim.total_energy() : 0.0;
    loop.next_frame = std::min(duration, every);
    loop.next_checkpoint =
        s.output.checkpoint > 0 ? s.output.checkpoint : std::numeric_limits<double>::infinity();
    record();
  }
  const double restarted_from = restart ? sim.time() : -1.0;

  Progress progress(opt.quiet, s.time.duration);
  // Progress is refreshed every this many steps between frames.
  const double chunk = 2000 * sim.dt();
  int stop_signal = 0;
  while (sim.time() < duration - 0.5 * sim.dt()) {
    if (opt.stop && (stop_signal = opt.stop->load()) != 0) break;
    if (sim.time() >= opt.stop_at - 0.5 * sim.dt()) {
      stop_signal = SIGTERM;
      break;
    }
    const double target = std::min({loop.next_frame, loop.next_checkpoint, opt.stop_at, sim.time() + chunk});
    if (!advance(target)) break;
    progress.update(sim.time(), sim.steps());
    if (sim.time() >= loop.next_frame - 0.5 * sim.dt()) {
      record();
      loop.next_frame = std::min(duration, ++loop.frame * every);
    }
    if (sim.time() >= loop.next_checkpoint - 0.5 * sim.dt() && sim.time() < duration - 0.5 * sim.dt()) {
      save();
      loop.next_checkpoint += s.output.checkpoint;
    }
  }
  const bool cancelled = stop_signal != 0;
  if (cancelled && !sim.watch().unstable) save();
  const double wall = wall_now();
  progress.finish();
  if (frames) frames->flush();
  if (gas_csv) gas_csv->flush();
  if (vtk) vtk->finish();
  // A run that ended needs its checkpoint no more.
  if (!cancelled && !opt.scene_text.empty()) remove_checkpoint(opt.out_dir);
  std::vector<SeriesPoint>& series = loop.series;
  const double e0 = loop.e0;

  double drift = std::numeric_limits<double>::quiet_NaN();
  if (lossless && e0 != 0.0 && !sim.watch().unstable) drift = (sim.total_energy() - e0) / std::abs(e0);
  SimResult r;
  r.unstable = sim.watch().unstable;
  r.cancelled = cancelled;
  r.stopped = stop_signal == SIGTERM;
  r.restarted_from = restarted_from;
  r.stopped_at = cancelled ? sim.time() : 0.0;
  r.reason = sim.watch().reason;
  r.wall_seconds = wall;
  r.steps = sim.steps();
  r.series = std::move(series);
  if (!r.unstable && !cancelled) {  // a finished run ends on a recorded frame
    r.snapshot.t = sim.time();
    for (const ParticleView& p : sim.snapshot()) r.snapshot.particles.push_back({p.id, p.x, p.y, p.vx, p.vy});
  }
  // An unstable or cancelled run is no result: it gets no label.
  if (classifier && classifier->frames() > 0 && !r.unstable && !cancelled) r.classification = classifier->result();
  // The probe's figures, summary.json's `impact` or `slip`.
  std::pair<std::string, Figures> probe;
  if (!sim.watch().unstable && impact_probe) probe = {"impact", impact_probe->metrics()};
  if (!sim.watch().unstable && slip_probe) probe = {"slip", slip_probe->metrics()};
  const char* status = r.unstable ? "unstable" : r.stopped ? "stopped" : cancelled ? "cancelled" : "ok";
  r.warnings = run_warnings(s, sim);
  write_summary((out / "summary.json").string(), s, sim, fig, wall, drift, status, restarted_from, r.classification,
                probe, r.warnings);
  const double particle_steps = static_cast<double>(sim.size()) * static_cast<double>(sim.steps());
  r.metrics = {{"wall_seconds", wall},
               {"steps", static_cast<double>(sim.steps())},
               {"simulated_seconds", sim.time()},
               {"particle_steps_per_second", wall > 0 ? particle_steps / wall : 0.0},
               {"max_overlap_ratio", sim.watch().max_overlap_ratio},
               {"collision_time", fig.collision_time},
               {"dt_over_collision_time", sim.dt() / fig.collision_time},
               {"kinetic_energy", sim.kinetic_energy()}};
  r.metrics.insert(r.metrics.end(), probe.second.begin(), probe.second.end());
  // The error indicators (docs/cli.md): energy drift where it means something.
  if (std::isfinite(drift)) r.metrics.push_back({"energy_drift", drift});
  if (sim.gas()) {
    const GasWatch& g = sim.gas_watch();
    r.metrics.push_back({"max_mass_residual", g.max_mass_residual});
    r.metrics.push_back({"max_momentum_residual", g.max_momentum_residual});
    if (g.fluid_steps > 0) r.metrics.push_back({"fluid_dt_mean", g.fluid_time / g.fluid_steps});
    r.metrics.push_back({"max_cfl", sim.gas_watch().max_cfl});
    r.metrics.push_back({"max_simple_iterations", static_cast<double>(sim.gas_watch().max_simple_iterations)});
    r.metrics.push_back({"gas_wall_seconds", sim.gas_watch().wall_seconds});
    r.metrics.push_back({"pressure_drop_mean", sim.gas_watch().pressure_drop_mean()});
    r.metrics.push_back({"pressure_noise", sim.gas_watch().pressure_noise()});
    // The noise against the mean: the indicator drawn beside the errors (reference value: indicator).
    if (const double mean = sim.gas_watch().pressure_drop_mean(); mean != 0)
      r.metrics.push_back({"pressure_noise_ratio", sim.gas_watch().pressure_noise() / std::abs(mean)});
    r.metrics.push_back({"pressure_drop_window_mean", sim.gas_watch().window_pressure_drop_mean()});
    r.metrics.push_back({"pressure_drop_window_steady", sim.steady_pressure_drop_window()});
    r.metrics.push_back({"pressure_gradient_interior_window", sim.interior_pressure_gradient_window()});
    r.metrics.push_back({"pressure_noise_window", sim.gas_watch().window_pressure_noise()});
    r.metrics.push_back({"wall_stress_window", wall_stress_window(s, sim)});
    r.metrics.push_back({"drag_imbalance_window", sim.gas_watch().window_drag_imbalance()});
  }
  return r;
}

}  // namespace pneumap
