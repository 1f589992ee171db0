#pragma once
// The DEM simulation: state plus the time-step algorithm. No I/O, no printing;
// the run driver observes it and writes files. step() reads like the algorithm:
//   half kick + drift  ->  neighbour list (if needed)  ->  contact forces
//   ->  body forces and wall feedback  ->  half kick
// (velocity Verlet for translation and rotation, as LAMMPS nve/sphere).
#include <cstdint>
#include <string>
#include <vector>

#include "dem/box.hpp"
#include "dem/case_config.hpp"
#include "common/errors.hpp"
#include "common/rng.hpp"
#include "dem/contact_forces.hpp"
#include "dem/insertion.hpp"
#include "dem/pair_list.hpp"
#include "dem/particle_state.hpp"
#include "dem/work_split.hpp"

namespace gr::dem {

enum class Phase : std::int32_t { Compaction = 0, Production = 1, Done = 2 };

// The top wall as one rigid body: it moves at V_wall in x (production) and in z
// by the pressure feedback  M dVz/dt = Fz - P_wall A - c M Vz  (Fz the force the
// particles exert on it). In steady state <dVz/dt> = <Vz> = 0, so the
// time-averaged wall stress equals P_wall.
struct TopWallBody {
  double z = 0;           // rigid-body reference height (its particles move with it)
  double vz = 0;
  double vx = 0;
  double force_x = 0, force_z = 0;  // force of the particles on the wall, last step
  double mass = 0;        // feedback mass
  double surface_offset = 0;  // lowest wall-particle bottom minus z
};

// Everything that defines the future of a run: a checkpoint stores exactly this.
struct SimulationState {
  ParticleState particles;
  Box box;
  PairList pairs;
  TopWallBody top_wall;
  Phase phase = Phase::Compaction;
  std::int64_t step = 0;            // steps taken in all phases
  std::int64_t phase_step = 0;      // steps taken in the current phase
  double bottom_surface = 0;        // highest bottom-wall particle top
  double growth_start_scale = 1;    // Lees-Edwards: initial radius scale
  std::int64_t compaction_steps = 0;  // length of the compaction phase
  double bottom_force_x = 0, bottom_force_z = 0;
};

class Simulation {
 public:
  // Prepares a fresh run from the case and seed (insertion; the compaction
  // phase then runs as ordinary steps).
  Simulation(const DemConfig& config, std::uint64_t seed);
  // Continues from a stored state (checkpoint restart).
  Simulation(const DemConfig& config, SimulationState state);

  // Advances one time step. Throws InstabilityError (NaN, or an overlap above
  // the limit) before the state is used any further.
  void step();

  const DemConfig& config() const { return config_; }
  const SimulationState& state() const { return s_; }
  SimulationState& mutable_state() { return s_; }
  const PairForces& pair_forces() const { return pair_forces_; }
  // Fixes how the team shares the particles (kicks, drift, gather) and the
  // pair list (contact test and forces) instead of balancing them from the
  // threads' times (dem/work_split.hpp); one positive share per thread.
  // Any shares give the same answer; for tests and benchmarks.
  void fix_thread_shares(const std::vector<double>& particle_shares, const std::vector<double>& pair_shares);
  // Fixes the form of the force loop's passes 1 and 2 instead of choosing
  // it by the list's size (ForcePasses, dem/contact_forces.hpp). Either
  // gives the same answer; for tests and benchmarks.
  void fix_force_passes(ForcePasses passes) { pair_forces_.force_passes = passes; }

  // Height of the plate over the top rough wall (wall_pass; docs/dem-model.md, "Top plate").
  double top_plate_z() const;
  std::int64_t compaction_steps() const { return s_.compaction_steps; }
  std::int64_t production_steps() const { return config_.delta_n * config_.n_out; }
  bool done() const { return s_.phase == Phase::Done; }
  double production_time() const {
    return s_.phase == Phase::Compaction ? 0.0 : static_cast<double>(s_.phase_step) * config_.dt;
  }
  double last_max_overlap() const { return last_max_overlap_; }

 private:
  // What the walls and the box do in one drift: the top wall's displacement
  // and velocity, and the Lees-Edwards compaction's radius scale.
  struct DriftTerms {
    double wall_dx, wall_dz, wall_vx, wall_vz, radius_scale;
  };
  // The body force of this phase (gravity, the split drive, the concave well).
  struct BodyForceTerms {
    double gx = 0, gz = 0, concave_z0 = 0, Ly = 0;
    bool concave = false, split = false, any = false;
  };
  // What the team of a step hands back to the serial code after it.
  struct StepOutcome {
    ContactSummary contacts;
    std::string wall_error;  // a particle below the floor plate
  };

  // The pieces of the fresh start: sizes, insertion, arrays, compaction length.
  struct FreeSizes {
    std::vector<double> radius;  // free particles, in id order
    double volume = 0;           // their total volume (area in 2D)
  };
  struct InsertedLayers {
    std::vector<Placed> bottom, free, top;
  };
  double max_radius() const;
  FreeSizes draw_free_sizes(std::uint64_t seed) const;
  InputError insertion_failure(std::size_t placed) const;
  void insert_periodic(const FreeSizes& sizes, Rng& rng, InsertedLayers& layers);
  void insert_between_walls(const FreeSizes& sizes, std::uint64_t seed, Rng& rng, InsertedLayers& layers);
  void store_particles(const InsertedLayers& layers);
  double compaction_time(double free_volume) const;

  void initialise_forces();
  // The pieces of step(); the *_block ones act on particles [b, e) only.
  void require_planar_invariant() const;
  void half_kick_block(std::size_t b, std::size_t e);
  DriftTerms advance_walls_and_box();
  // The first half kick and the drift of particles [b, e) (one loop outside
  // compaction), and the copy of their records for the force passes
  // (copy_particle_records); returns the largest squared displacement from
  // the affine shear (pair_list.hpp).
  double kick_and_drift_block(const DriftTerms& d, const AffineShear& shear, std::size_t b, std::size_t e);
  void rebuild_neighbours();
  // The blocks of this step's force loop from the two splits and the current list (serial).
  void prepare_team_split(std::size_t team);
  void forces_and_second_kick(const TeamMember& me, StepOutcome& out);  // every thread of the team calls it
  void evaluate_forces();  // serial form, for the first evaluation
  void check_stability(const ContactSummary& cs);
  bool has_wall_pass() const;
  void wall_pass();
  BodyForceTerms body_force_terms() const;
  void body_forces_block(const BodyForceTerms& b, std::size_t k0, std::size_t k1);
  void top_wall_feedback_kick();
  void advance_phase();
  double radius_scale() const;

  DemConfig config_;
  ContactParams law_;
  NeighbourSettings neighbour_;
  SimulationState s_;
  PairForces pair_forces_;
  std::vector<double> max_displacement2_;  // per thread of the last step
  SpinBarrier barrier_;                     // the step's team barriers (thread_team.hpp)
  WorkSplit particle_split_, pair_split_;   // the team's shares, balanced every few steps
  TeamSplit team_split_;                    // this step's blocks of both (prepare_team_split)
  int steps_since_rebalance_ = 0;
  static constexpr int kStepsPerRebalance = 32;  // ~3-5 ms of steps at N = 2000: many timer ticks
  double last_max_overlap_ = 0;
};

}  // namespace gr::dem
