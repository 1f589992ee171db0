#include "dem/run_driver.hpp"

#include <filesystem>
#include <memory>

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

}  // namespace

RunResult run_case(const RunRequest& r) {
  const DemConfig& c = r.dem_case.config;
  RunResult result;
  RunSeries series;
  std::unique_ptr<Simulation> sim;
  std::int64_t dump_frames = 0;

  if (r.restart) {
    if (!std::filesystem::exists(r.paths.checkpoint_file)) {
      throw InputError(r.paths.checkpoint_file, 0, "--restart", "no checkpoint to restart from");
    }
    CheckpointData cp = read_checkpoint(r.paths.checkpoint_file);
    if (cp.seed != r.seed) {
      throw InputError(r.paths.checkpoint_file, 0, "--seed",
                       "checkpoint was made with seed " + std::to_string(cp.seed));
    }
    if (cp.case_effective != r.dem_case.effective) {
      throw InputError(r.paths.checkpoint_file, 0, "case", "checkpoint was made from a different case");
    }
    check_matches_case(cp, c, r.paths.checkpoint_file);
    {
      h5::File f(r.paths.checkpoint_file, h5::Mode::ReadOnly);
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
    const SimulationState& s = sim->state();
    const bool producing = s.phase != Phase::Compaction;
    if (producing && s.phase_step > 0 && s.phase_step % c.delta_n == 0) {
      const std::int64_t index = s.phase_step / c.delta_n;
      series.rows.push_back(measure(*sim));
      const bool dump_due = dump && index % c.dump_every == 0;
      if (dump_due || !r.observers.empty()) {
        const std::vector<double> stress = particle_contact_stress(s.particles, s.box, s.pairs, sim->pair_forces());
        if (dump_due) dump->append(s, sim->production_time(), stress);
        const OutputContext ctx{*sim, index, stress};
        for (RunObserver* o : r.observers) o->on_output(ctx);
      }
    }
    if (!sim->done() && s.step % c.checkpoint_every == 0) write_checkpoint_now();
    if (r.progress && (s.step % kProgressEvery == 0 || sim->done())) {
      progress.step = s.step;
      progress.phase = s.phase;
      progress.production_time = sim->production_time();
      r.progress(progress);
    }
  }

  result.fingerprint = state_fingerprint(sim->state()).hex();
  result.steps = sim->state().step;
  result.outputs = static_cast<std::int64_t>(series.rows.size());
  result.finished = true;
  write_run_file(r.paths.run_file, meta, series, result.fingerprint, true, run_file_extras());
  if (dump) dump->finish();
  return result;
}

}  // namespace gr::dem
