#include "dem/run_driver.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>
#include <utility>

#include "common/errors.hpp"
#include "dem/checkpoint.hpp"
#include "dem/h5md_dump.hpp"
#include "dem/observables.hpp"
#include "dem/run_series.hpp"

namespace gr::dem {
namespace {

constexpr std::int64_t kProgressEvery = 200;

RunMetadata metadata(const RunRequest& r, const Simulation& sim) {
  const DemConfig& c = r.dem_case.config;
  RunMetadata m;
  m.case_info = case_info(r.dem_case, r.seed);
  m.dt = c.dt;
  m.tau_c = c.tau_c;
  m.compaction_steps = sim.compaction_steps();
  m.delta_n = c.delta_n;
  return m;
}

std::string where(const SimulationState& s) {
  std::ostringstream m;
  m << "unstable at step " << s.step << " (" << (s.phase == Phase::Compaction ? "compaction" : "production")
    << " step " << s.phase_step << ")";
  return m.str();
}

// The integrated quantities no force check sees: the top wall's rigid body and
// the Lees-Edwards shift. Cheap (a few scalars), so checked after every step.
void check_integrated_finite(const Simulation& sim) {
  const SimulationState& s = sim.state();
  const TopWallBody& w = s.top_wall;
  const struct {
    const char* name;
    double value;
  } values[] = {{"top-wall height", w.z},          {"top-wall velocity z", w.vz},
                {"top-wall velocity x", w.vx},      {"top-wall force z", w.force_z},
                {"top-wall force x", w.force_x},    {"bottom-wall force z", s.bottom_force_z},
                {"Lees-Edwards shift", s.box.le_shift}};
  for (const auto& v : values) {
    if (std::isfinite(v.value)) continue;
    const DemConfig& c = sim.config();
    std::ostringstream m;
    m << where(s) << ": the " << v.name << " is " << v.value << " (dt/tau_c = " << c.dt_over_tc
      << ", load.top_wall_damping = " << c.top_wall_damping << " t0-1, load.V_wall_over_V0 = " << c.V_wall / c.V0
      << ", load.top_wall_mass_factor = " << c.top_wall_mass_factor
      << "); the wall feedback is unstable: lower load.top_wall_damping (damping x dt must stay well below 1) or the "
         "wall speed";
    throw InstabilityError(m.str());
  }
}

// An output row is never stored with a non-finite value.
void check_row_finite(const Simulation& sim, const std::vector<double>& row) {
  const auto& cols = series_columns();
  for (std::size_t k = 0; k < row.size(); ++k) {
    if (std::isfinite(row[k])) continue;
    std::ostringstream m;
    m << where(sim.state()) << ": the output " << (k < cols.size() ? cols[k].name : "?") << " is " << row[k]
      << " (dt/tau_c = " << sim.config().dt_over_tc << ")";
    throw InstabilityError(m.str());
  }
}

// The state a run starts from: a fresh Simulation, or everything a
// checkpoint holds (the state, the time series so far, the dump's frame
// count; the observers restored from it).
struct RunStart {
  std::unique_ptr<Simulation> sim;
  RunSeries series;
  std::int64_t dump_frames = 0;
};

// The checkpoint a restart reads: the newest, or the one before it when the
// newest is missing or unreadable (a crash between the two renames of
// write_checkpoint, a damaged file): docs/file-formats.md, "Failures and
// recovery". Returns the data and the file it came from.
std::pair<CheckpointData, std::string> read_newest_checkpoint(const RunPaths& paths) {
  std::string checkpoint_file = paths.checkpoint_file;
  const std::string previous = previous_checkpoint_name(checkpoint_file);
  if (!std::filesystem::exists(checkpoint_file)) {
    if (!std::filesystem::exists(previous))
      throw InputError(paths.checkpoint_file, 0, "--restart", "no checkpoint to restart from");
    std::fprintf(stderr, "dem-run: %s is missing; restarting from the previous checkpoint %s\n",
                 checkpoint_file.c_str(), previous.c_str());
    return {read_checkpoint(previous), previous};
  }
  try {
    return {read_checkpoint(checkpoint_file), checkpoint_file};
  } catch (const IoError& e) {
    if (!std::filesystem::exists(previous)) throw;
    std::fprintf(stderr,
                 "dem-run: %s\ndem-run: restarting from the previous checkpoint %s (it replaces the "
                 "unreadable one)\n",
                 e.what(), previous.c_str());
    CheckpointData cp = read_checkpoint(previous);
    // The readable one takes the newest's name, so the next checkpoint keeps
    // it as the previous one (not the unreadable file).
    std::error_code ec;
    std::filesystem::rename(previous, checkpoint_file, ec);
    return {std::move(cp), ec ? previous : checkpoint_file};
  }
}

RunStart resume_run(const RunRequest& r) {
  auto [cp, checkpoint_file] = read_newest_checkpoint(r.paths);
  if (cp.seed != r.seed) {
    throw InputError(checkpoint_file, 0, "--seed", "checkpoint was made with seed " + std::to_string(cp.seed));
  }
  if (!same_effective_case(cp.case_effective, r.dem_case)) {
    throw InputError(checkpoint_file, 0, "case", "checkpoint was made from a different case");
  }
  check_matches_case(cp, r.dem_case.config, r.paths.checkpoint_file);
  {
    h5::File f(checkpoint_file, h5::Mode::ReadOnly);
    for (std::size_t k = 0; k < r.observers.size(); ++k) {
      h5::Handle g = h5::ensure_group(f.id(), "observers/" + std::to_string(k));
      r.observers[k]->restore(g.id());
    }
  }
  RunStart start;
  start.series = std::move(cp.series);
  start.dump_frames = cp.dump_frames;
  start.sim = std::make_unique<Simulation>(r.dem_case.config, std::move(cp.state));
  return start;
}

// A periodic action of the run loop (as HOOMD-blue's writers): after every
// step, each writer whose trigger fires runs, in the order of the list.
struct Writer {
  std::function<bool(const SimulationState&)> due;
  std::function<void(const SimulationState&)> write;
};

// The run's outputs: the time-series row, the dump frame and the observers,
// at every delta_n production steps.
class OutputRecorder {
 public:
  OutputRecorder(const RunRequest& r, const Simulation& sim, RunSeries& series, H5mdDump* dump)
      : r_(r), sim_(sim), series_(series), dump_(dump) {}

  bool due(const SimulationState& s) const {
    const std::int64_t delta_n = r_.dem_case.config.delta_n;
    return s.phase != Phase::Compaction && s.phase_step > 0 && s.phase_step % delta_n == 0;
  }

  void record(const SimulationState& s) {
    const DemConfig& c = r_.dem_case.config;
    const std::int64_t index = s.phase_step / c.delta_n;
    series_.rows.push_back(measure(sim_));
    check_row_finite(sim_, series_.rows.back());
    const bool dump_due = dump_ && index % c.dump_every == 0;
    if (!dump_due && r_.observers.empty()) return;
    const std::vector<double> stress = particle_contact_stress(s.particles, s.box, s.pairs, sim_.pair_forces());
    if (dump_due) dump_->append(s, sim_.production_time(), stress);
    const OutputContext ctx{sim_, index, stress};
    for (RunObserver* o : r_.observers) o->on_output(ctx);
  }

 private:
  const RunRequest& r_;
  const Simulation& sim_;
  RunSeries& series_;
  H5mdDump* dump_;
};

// The checkpoint and the run file beside it (the run file is rewritten at
// every checkpoint, so that an unfinished run can be read).
class CheckpointWriter {
 public:
  CheckpointWriter(const RunRequest& r, const Simulation& sim, const RunSeries& series, const H5mdDump* dump,
                   RunMetadata meta)
      : r_(r), sim_(sim), series_(series), dump_(dump), meta_(std::move(meta)) {}

  bool due(const SimulationState& s) const {
    return !sim_.done() && s.step % r_.dem_case.config.checkpoint_every == 0;
  }

  void write(const SimulationState& s) {
    write_checkpoint(r_.paths.checkpoint_file, s, series_, dump_ ? dump_->frames() : 0, r_.seed,
                     r_.dem_case.effective, [&](h5::Location root) {
                       for (std::size_t k = 0; k < r_.observers.size(); ++k) {
                         h5::Handle g = h5::ensure_group(root, "observers/" + std::to_string(k));
                         r_.observers[k]->save(g.id());
                       }
                     });
    write_run_file(r_.paths.run_file, meta_, series_, "", false, run_file_extras());
    last_step_ = s.step;
  }

  void write_final(const std::string& fingerprint) const {
    write_run_file(r_.paths.run_file, meta_, series_, fingerprint, true, run_file_extras());
  }

  std::int64_t last_step() const { return last_step_; }
  void set_last_step(std::int64_t step) { last_step_ = step; }

 private:
  std::vector<RunFileExtra> run_file_extras() const {
    std::vector<RunFileExtra> extras;
    for (RunObserver* o : r_.observers) extras.push_back([o](h5::Location f) { o->write_results(f); });
    return extras;
  }

  const RunRequest& r_;
  const Simulation& sim_;
  const RunSeries& series_;
  const H5mdDump* dump_;
  RunMetadata meta_;
  std::int64_t last_step_ = -1;  // step of the checkpoint this run wrote or restarted from; -1: none yet
};

RunResult result_of(const Simulation& sim, const RunSeries& series, bool finished, bool restarted,
                    std::int64_t first_step) {
  RunResult result;
  result.resumed_from_checkpoint = restarted;
  result.resumed_at_step = restarted ? first_step : 0;
  result.fingerprint = state_fingerprint(sim.state()).hex();
  result.steps = sim.state().step;
  result.outputs = static_cast<std::int64_t>(series.rows.size());
  result.finished = finished;
  return result;
}

// What an instability leaves behind, said after its message.
std::string kept_after_instability(const CheckpointWriter& checkpoints, const RunRequest& r, std::int64_t first_step) {
  const std::int64_t every = r.dem_case.config.checkpoint_every;
  if (checkpoints.last_step() >= 0) {
    return "; the last good checkpoint (step " + std::to_string(checkpoints.last_step()) + ", " +
           r.paths.checkpoint_file + ") and the run file are kept";
  }
  return "; nothing was kept: the run stopped before its first checkpoint (due at step " +
         std::to_string((first_step / every + 1) * every) + ")";
}

}  // namespace

RunResult run_case(const RunRequest& r) {
  const DemConfig& c = r.dem_case.config;
  RunStart start = r.restart ? resume_run(r) : RunStart{std::make_unique<Simulation>(c, r.seed), {}, 0};
  Simulation& sim = *start.sim;
  RunSeries& series = start.series;
  const std::int64_t first_step = sim.state().step;

  std::unique_ptr<H5mdDump> dump;
  if (c.dump_every > 0) {
    const double le_velocity = c.geometry == Geometry::LeesEdwards ? c.shear_rate * sim.state().box.Lz : 0.0;
    dump = std::make_unique<H5mdDump>(r.paths.dump_file, sim.state(), r.restart, start.dump_frames, le_velocity);
  }
  OutputRecorder outputs(r, sim, series, dump.get());
  CheckpointWriter checkpoints(r, sim, series, dump.get(), metadata(r, sim));
  if (r.restart) checkpoints.set_last_step(first_step);
  Progress progress;
  progress.total_steps = sim.compaction_steps() + sim.production_steps();
  progress.particles = static_cast<std::int64_t>(sim.state().particles.size());

  const std::vector<Writer> writers = {
      {[&](const SimulationState& s) { return outputs.due(s); },
       [&](const SimulationState& s) { outputs.record(s); }},
      {[&](const SimulationState& s) { return checkpoints.due(s); },
       [&](const SimulationState& s) { checkpoints.write(s); }},
      {[&](const SimulationState& s) { return r.progress && (s.step % kProgressEvery == 0 || sim.done()); },
       [&](const SimulationState& s) {
         progress.step = s.step;
         progress.phase = s.phase;
         progress.production_time = sim.production_time();
         r.progress(progress);
       }},
  };

  try {
    while (!sim.done()) {
      if (r.max_steps > 0 && sim.state().step - first_step >= r.max_steps) {  // the end of a chunk
        checkpoints.write(sim.state());
        return result_of(sim, series, false, r.restart, first_step);
      }
      sim.step();
      check_integrated_finite(sim);
      for (const Writer& w : writers) {
        if (w.due(sim.state())) w.write(sim.state());
      }
    }
  } catch (const InstabilityError& e) {
    throw InstabilityError(e.what() + kept_after_instability(checkpoints, r, first_step));
  }

  const RunResult result = result_of(sim, series, true, r.restart, first_step);
  checkpoints.write_final(result.fingerprint);
  if (dump) dump->finish();
  // Finished: the previous checkpoint only served recovery of an unfinished run.
  std::error_code ec;
  std::filesystem::remove(previous_checkpoint_name(r.paths.checkpoint_file), ec);
  return result;
}

}  // namespace gr::dem
