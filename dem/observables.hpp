#pragma once
// Scalar observables of one instant, for the run file's time series: what a
// user looks at to judge whether a run has reached steady state.
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "common/fingerprint.hpp"
#include "dem/simulation.hpp"

namespace gr::dem {

struct SeriesColumn {
  const char* name;
  const char* unit;     // unit string of docs/file-formats.md (3D)
  const char* doc;
  const char* unit_2d;  // the unit in a 2D run where it differs (energies), else nullptr
  // The unit string for a run of this dimension.
  const char* unit_for(int dimension) const { return dimension == 2 && unit_2d ? unit_2d : unit; }
};

// The time-series columns, in the order measure() fills them.
const std::vector<SeriesColumn>& series_columns();

// One row of the time series (values in the order of series_columns()).
std::vector<double> measure(const Simulation& sim);

// Hash of the final state, in particle-id order: positions, velocities,
// angular velocities, the top wall and the step count.
Fingerprint state_fingerprint(const SimulationState& s);

}  // namespace gr::dem
