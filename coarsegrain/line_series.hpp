#pragma once
// Two-dimensional fields for flows that vary in y and z (the inclined chute):
// instantaneous fields on lines parallel to x at (y_j, z_k), weighted by the
// exact overlap length of each line with each sphere, 2 sqrt(r^2 - dy^2 - dz^2)
// (Kim & Kamrin: 50 x 60 lines). y is periodic.
#include <cstddef>
#include <vector>

#include "coarsegrain/particle_frame.hpp"
#include "coarsegrain/snapshot_bins.hpp"

namespace gr::coarsegrain {

struct LineGrid {
  std::size_t ny = 50, nz = 60;
  double Ly = 0;            // y_j = (j + 1/2) Ly / ny
  double z0 = 0, dz = 0.5;  // z_k = z0 + (k + 1/2) dz
  double y(std::size_t j) const { return (static_cast<double>(j) + 0.5) * Ly / static_cast<double>(ny); }
  double z(std::size_t k) const { return z0 + (static_cast<double>(k) + 0.5) * dz; }
  std::size_t lines() const { return ny * nz; }
};

// ny x nz lines over y in [0, Ly) and z from the floor (the highest bottom-wall
// particle top, or the lowest free particle) to one diameter above the highest
// free particle.
LineGrid line_grid_for(const ParticleFrame& frame, std::size_t ny, std::size_t nz);

enum LineComponent : std::size_t {
  kLWeight = 0, kLPhi,
  kLVx, kLVy, kLVz,
  kLTxx, kLTyy, kLTzz, kLTxy, kLTxz, kLTyz,
  kLSxx, kLSyy, kLSzz, kLSxy, kLSxz, kLSyz,  // symmetrised total stress (kinetic + contact)
  kLineComponents
};

const char* line_component_name(std::size_t c);

// v and T phi-weighted over a bin's snapshots, the rest plain means.
const BinRule& line_bin_rule();

// Transient indicators per snapshot: the summed |v_x| and phi over all lines.
enum LineIndicator : std::size_t { kSpeedIndicator = 0, kLinePackingIndicator, kLineIndicators };
const char* line_indicator_name(std::size_t i);
std::vector<double> line_indicators(const LineGrid& grid, const double* row);

struct LineSeries {
  LineGrid grid;
  double Lx = 0;
  double floor = 0;                 // floor surface of the first snapshot
  std::vector<double> time;         // one per snapshot
  std::vector<double> indicators;   // [snapshot][LineIndicator]
  SnapshotBins bins;                // rows [j * nz + k][component] (snapshot_bins.hpp)
  std::size_t snapshots() const { return time.size(); }
};

// bin_length: consecutive snapshots kept as one bin (1: every snapshot).
LineSeries make_line_series(const ParticleFrame& frame, std::size_t ny, std::size_t nz, std::size_t bin_length = 1);
// Adds one snapshot: phi, v, T (the paper's, about each line's own velocity)
// and sigma (kinetic plus the symmetrised contact stress, per Lx) on every
// line, by the accumulator the planes use (snapshot_accumulator.hpp). Only
// free particles contribute.
void add_line_snapshot(LineSeries& series, const ParticleFrame& frame);

}  // namespace gr::coarsegrain
