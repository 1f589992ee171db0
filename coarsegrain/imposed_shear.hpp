#pragma once
// The Lees-Edwards check of the temperature definitions (docs/coarse-graining.md,
// "Temperature: two definitions and a check"). In a wall-free box sheared at
// the rate gamma_dot the mean flow is imposed, v_x = gamma_dot z + c, so the
// fluctuation about it is a reference that needs no coarse-grained mean at
// all. Each stored definition (the paper's, the centre one, the centre one
// plus the collective variance) is compared with it on the bulk of the box.
// Pure computation on frames and series; no I/O.
#include <cstddef>
#include <vector>

#include "coarsegrain/particle_frame.hpp"
#include "coarsegrain/planar_series.hpp"

namespace gr::coarsegrain {

// The imposed profile at each particle's centre, gamma_dot z_i + c, with c the
// mass-weighted mean of v_x - gamma_dot z over the free particles (a constant
// of the motion: a particle that crosses z = Lz changes v_x by the image
// velocity gamma_dot Lz and z by Lz). Masses from the radii (r^dimension).
std::vector<double> imposed_profile_velocity(const ParticleFrame& frame, double shear_rate);

struct BulkValue {
  double value = 0, error = 0;  // error: block jackknife over the steady snapshots
};

struct ImposedShearComparison {
  double shear_rate = 0;
  std::size_t start = 0, snapshots_used = 0, blocks = 0;
  double strain = 0;                  // gamma_dot x averaging time
  BulkValue phi, P, mu, I;            // I from the imposed gamma_dot and the bulk P
  BulkValue theta_paper, theta_centre, theta_collective, theta_imposed;
  // Each definition's relative difference from the reference, Theta / Theta_imposed - 1,
  // jackknifed as a ratio: the definitions come from the same particles, so
  // its error is far smaller than the two errors combined as independent.
  BulkValue excess_paper, excess_centre, excess_collective;
  // The paper's expected excess over the centre definition, gamma_dot^2 <dz^2> / P,
  // with <dz^2> the cross-section-weighted mean square distance of a particle's
  // planes from its centre (r^2/4 for a disk, r^2/5 for a sphere; volume-weighted over particles).
  double predicted_paper_excess = 0;
};

// series: the planar series of the run (add_planar_snapshot); txx_imposed:
// [snapshot][plane] planar_txx_about(series, frame, imposed_profile_velocity(frame, gd));
// mean_square_offset: the volume-weighted <dz^2> of the particles. Bulk values
// are plane-weight-weighted means over the box at each snapshot, averaged over
// [start, end) in `blocks` jackknife blocks.
ImposedShearComparison compare_with_imposed_profile(const PlanarSeries& series,
                                                    const std::vector<std::vector<double>>& txx_imposed,
                                                    double shear_rate, double mean_square_offset, std::size_t start,
                                                    std::size_t blocks);

// The volume-weighted mean over the free particles of the mean square distance
// of a particle's planes from its centre (r^2/4 in 2D, r^2/5 in 3D).
double mean_square_plane_offset(const ParticleFrame& frame);

}  // namespace gr::coarsegrain
