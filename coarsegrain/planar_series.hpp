#pragma once
// Planar coarse-graining (docs/coarse-graining.md; Kim & Kamrin, "When steady state is
// reached"): at each snapshot, instantaneous fields on planes z_k from exact
// particle cross-sections, kept as a series (in bins of consecutive snapshots,
// snapshot_bins.hpp) so that time averages, their correlation-aware errors and
// the transient can be computed afterwards.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "coarsegrain/particle_frame.hpp"
#include "coarsegrain/snapshot_bins.hpp"

namespace gr::coarsegrain {

struct PlanarGrid {
  double z0 = 0;          // height of plane 0
  double spacing = 0.25;  // d; docs/coarse-graining.md: at most 0.5 d
  std::size_t count = 0;
  double z(std::size_t k) const { return z0 + spacing * static_cast<double>(k); }
};

// Planes every `spacing` over the frame's free particles, from the lowest to
// the highest centre, padded by one diameter: used at the first snapshot.
// In a periodic (Lees-Edwards) box the planes tile [0, Lz) instead.
PlanarGrid planar_grid_for(const ParticleFrame& frame, double spacing);


// Components stored per plane and snapshot.
enum PlanarComponent : std::size_t {
  kWeight = 0,          // sum_i A_ki (area in 3D, length in 2D)
  kPhi,                 // sum_i A_ki / A
  kVx, kVy, kVz,        // instantaneous velocity field
  kTxx, kTyy, kTzz, kTxy, kTxz, kTyz,  // temperature tensor about the plane's velocity (the paper's)
  kTxxCentre,           // T_xx about the mean velocity at each particle's own centre (interpolated)
  kSxx, kSyy, kSzz, kSxy, kSxz, kSyz,  // symmetrised total stress (kinetic + contact), as on lines
  kWallBottom, kWallTop,  // wall surfaces of this snapshot (same value on every plane)
  kVxBinVariance,       // phi-weighted variance of v_x over a bin's snapshots (0 for one snapshot)
  kPlanarComponents
};

const char* planar_component_name(std::size_t c);

// How the components combine over a bin: v, T (both) phi-weighted, the rest
// plain means, and the within-bin variance of v_x.
const BinRule& planar_bin_rule();

// Scalar indicators of the transient, one set per snapshot (planar_profiles
// detects the start of the steady state on them): the slope of the velocity
// profile (first moment), and the plane-averaged shear stress, temperature
// and packing fraction.
enum PlanarIndicator : std::size_t {
  kSlopeIndicator = 0, kShearStressIndicator, kTemperatureIndicator, kPackingIndicator, kPlanarIndicators
};
const char* planar_indicator_name(std::size_t i);

struct PlanarSeries {
  PlanarGrid grid;
  int dimension = 3;
  double area = 0;                  // A = Lx Ly (3D) or Lx (2D)
  bool periodic_z = false;          // Lees-Edwards: planes cover [0, Lz) and see images
  std::vector<double> time;         // one per snapshot
  std::vector<double> indicators;   // [snapshot][PlanarIndicator]
  SnapshotBins bins;                // rows [plane][component]; a bin's mean as planar_bin_rule() says
  std::size_t snapshots() const { return time.size(); }
  // Component c of plane k in closed bin b (with one snapshot per bin: snapshot b).
  double at(std::size_t b, std::size_t k, std::size_t c) const {
    return bins.means[(b * grid.count + k) * kPlanarComponents + c];
  }
};

// An empty series on the grid for this frame, keeping bins of `bin_length`
// consecutive snapshots (1: every snapshot).
PlanarSeries make_planar_series(const ParticleFrame& frame, double spacing, std::size_t bin_length = 1);

// The indicators of one snapshot row ([plane][component]) on this grid.
std::vector<double> planar_indicators(const PlanarGrid& grid, const double* row);

// Adds one snapshot. Only free particles (kind 0) contribute; the wall
// surfaces are the highest bottom-wall particle top and the lowest top-wall
// particle bottom (NaN-free: absent walls give the grid's ends).
// Two temperatures are kept (docs/coarse-graining.md, "Temperature"): T about
// the plane's own velocity for every plane a particle cuts (the paper's), and
// T_xx about the mean velocity at the particle's centre, interpolated
// linearly between the planes that bracket it.
void add_planar_snapshot(PlanarSeries& series, const ParticleFrame& frame);

// Adds one snapshot given as its row ([plane][component], as add_planar_snapshot
// computes it): its indicators, and the row to the bins.
void add_planar_row(PlanarSeries& series, double time, const std::vector<double>& row);

// T_xx on each plane of the series' grid about a reference x velocity given per
// particle (evaluated at its centre, in the frame's own image): sum_i A_ki
// (v_x,i - reference_i)^2 / sum_i A_ki, 0 on an empty plane; wall particles
// (and their entries) are ignored. add_planar_snapshot's T_xx_centre is this
// with the interpolated plane means; the Lees-Edwards check
// (coarsegrain/imposed_shear.hpp) uses the imposed profile.
std::vector<double> planar_txx_about(const PlanarSeries& series, const ParticleFrame& frame,
                                     const std::vector<double>& reference_vx);

}  // namespace gr::coarsegrain
