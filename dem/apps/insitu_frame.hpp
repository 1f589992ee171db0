#pragma once
// The bridge from the DEM's state to coarsegrain's ParticleFrame, shared by
// the in-situ observers (insitu_planar.hpp, insitu_lines.hpp): a view, no copy.
#include <vector>

#include "coarsegrain/particle_frame.hpp"
#include "dem/simulation.hpp"

namespace gr::dem {

// A frame view of the simulation's current state (memory order).
coarsegrain::ParticleFrame frame_of(const Simulation& sim, const std::vector<double>& contact_stress);

}  // namespace gr::dem
