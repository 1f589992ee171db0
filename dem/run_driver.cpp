#include "dem/run_driver.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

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

}  // namespace

RunResult run_case(const RunRequest& r) {
  const DemConfig& c = r.dem_case.config;
  RunResult result;
  RunSeries series;
  std::unique_ptr<Simulation> sim;
  std::int64_t dump_frames = 0;

  if (r.restart) {
    // The newest checkpoint, or the one before it when the newest is missing
    // or unreadable (a crash between the two renames of write_checkpoint, a
    // damaged file): docs/file-formats.md, "Failures and recovery".
    std::string checkpoint_file = r.paths.checkpoint_file;
    const std::string previous = previous_checkpoint_name(checkpoint_file);
    CheckpointData cp;
    if (!std::filesystem::exists(checkpoint_file)) {
      if (!std::filesystem::exists(previous))
        throw InputError(r.paths.checkpoint_file, 0, "--restart", "no checkpoint to restart from");
      std::fprintf(stderr, "dem-run: %s is missing; restarting from the previous checkpoint %s\n",
                   checkpoint_file.c_str(), previous.c_str());
      checkpoint_file = previous;
      cp = read_checkpoint(checkpoint_file);
    } else {
      try {
        cp = read_checkpoint(checkpoint_file);
      } catch (const IoError& e) {
        if (!std::filesystem::exists(previous)) throw;
        std::fprintf(stderr,
                     "dem-run: %s\ndem-run: restarting from the previous checkpoint %s (it replaces the "
                     "unreadable one)\n",
                     e.what(), previous.c_str());
        cp = read_checkpoint(previous);
        // The readable one takes the newest's name, so the next checkpoint
        // keeps it as the previous one (not the unreadable file).
        std::error_code ec;
        std::filesystem::rename(previous, checkpoint_file, ec);
        if (ec) checkpoint_file = previous;
      }
    }
    if (cp.seed != r.seed) {
      throw InputError(checkpoint_file, 0, "--seed",
                       "checkpoint was made with seed " + std::to_string(cp.seed));
    }
    if (cp.case_effective != r.dem_case.effective) {
      throw InputError(checkpoint_file, 0, "case", "checkpoint was made from a different case");
    }
    check_matches_case(cp, c, r.paths.checkpoint_file);
    {
      h5::File f(checkpoint_file, h5::Mode::ReadOnly);
      for (std::size_t k = 0; k < r.observers.size(); ++k) {
        h5::Handle g = h5::ensure_group(f.id(), "observers/" + std::to_string(k));
        r.observers[k]->restore(g.id());
      }
    }
    series = std::move(cp.series);
    dump_frames = cp.dump_frames;
    result.resumed_from_checkpoint = true;
    result.resumed_at_step = cp.state.step;
    sim = std::make_unique<Simulation>(c, std::move(cp.state));
  } else {
    sim = std::make_unique<Simulation>(c, r.seed);
  }

  const RunMetadata meta = metadata(r, *sim);
  std::unique_ptr<H5mdDump> dump;
  if (c.dump_every > 0) {
    const double le_velocity = c.geometry == Geometry::LeesEdwards ? c.shear_rate * sim->state().box.Lz : 0.0;
    dump = std::make_unique<H5mdDump>(r.paths.dump_file, sim->state(), r.restart, dump_frames, le_velocity);
  }
  auto run_file_extras = [&]() {
    std::vector<RunFileExtra> extras;
    for (RunObserver* o : r.observers) extras.push_back([o](h5::Location f) { o->write_results(f); });
    return extras;
  };

  const std::int64_t total = sim->compaction_steps() + sim->production_steps();
  Progress progress;
  progress.total_steps = total;
  progress.particles = static_cast<std::int64_t>(sim->state().particles.size());

  const std::int64_t first_step = sim->state().step;
  auto write_checkpoint_now = [&]() {
    write_checkpoint(r.paths.checkpoint_file, sim->state(), series, dump ? dump->frames() : 0, r.seed,
                     r.dem_case.effective, [&](h5::Location root) {
                       for (std::size_t k = 0; k < r.observers.size(); ++k) {
                         h5::Handle g = h5::ensure_group(root, "observers/" + std::to_string(k));
                         r.observers[k]->save(g.id());
                       }
                     });
    write_run_file(r.paths.run_file, meta, series, "", false, run_file_extras());
  };
  // What an instability leaves behind: the checkpoint this run wrote or
  // restarted from, or nothing yet.
  std::int64_t checkpoint_step = r.restart ? first_step : -1;
  try {
  while (!sim->done()) {
    if (r.max_steps > 0 && sim->state().step - first_step >= r.max_steps) {
      write_checkpoint_now();
      result.fingerprint = state_fingerprint(sim->state()).hex();
      result.steps = sim->state().step;
      result.outputs = static_cast<std::int64_t>(series.rows.size());
      result.finished = false;
      return result;
    }
    sim->step();
    check_integrated_finite(*sim);
    const SimulationState& s = sim->state();
    const bool producing = s.phase != Phase::Compaction;
    if (producing && s.phase_step > 0 && s.phase_step % c.delta_n == 0) {
      const std::int64_t index = s.phase_step / c.delta_n;
      series.rows.push_back(measure(*sim));
      check_row_finite(*sim, series.rows.back());
      const bool dump_due = dump && index % c.dump_every == 0;
      if (dump_due || !r.observers.empty()) {
        const std::vector<double> stress = particle_contact_stress(s.particles, s.box, s.pairs, sim->pair_forces());
        if (dump_due) dump->append(s, sim->production_time(), stress);
        const OutputContext ctx{*sim, index, stress};
        for (RunObserver* o : r.observers) o->on_output(ctx);
      }
    }
    if (!sim->done() && s.step % c.checkpoint_every == 0) {
      write_checkpoint_now();
      checkpoint_step = s.step;
    }
    if (r.progress && (s.step % kProgressEvery == 0 || sim->done())) {
      progress.step = s.step;
      progress.phase = s.phase;
      progress.production_time = sim->production_time();
      r.progress(progress);
    }
  }
  } catch (const InstabilityError& e) {
    std::string note;
    if (checkpoint_step >= 0) {
      note = "; the last good checkpoint (step " + std::to_string(checkpoint_step) + ", " +
             r.paths.checkpoint_file + ") and the run file are kept";
    } else {
      note = "; nothing was kept: the run stopped before its first checkpoint (due at step " +
             std::to_string((first_step / c.checkpoint_every + 1) * c.checkpoint_every) + ")";
    }
    throw InstabilityError(e.what() + note);
  }

  result.fingerprint = state_fingerprint(sim->state()).hex();
  result.steps = sim->state().step;
  result.outputs = static_cast<std::int64_t>(series.rows.size());
  result.finished = true;
  write_run_file(r.paths.run_file, meta, series, result.fingerprint, true, run_file_extras());
  if (dump) dump->finish();
  // Finished: the previous checkpoint only served recovery of an unfinished run.
  std::error_code ec;
  std::filesystem::remove(previous_checkpoint_name(r.paths.checkpoint_file), ec);
  return result;
}

}  // namespace gr::dem
