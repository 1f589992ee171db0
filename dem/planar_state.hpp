#pragma once
// The invariant of a 2D run that the planar force loop and integrator rely
// on (dem/contact_forces.cpp, dem/simulation.cpp): disks move in the x-z
// plane, so y, v_y, w_x, w_z, the y components of force and torque and the
// reference positions y0 are all +0 (bitwise: a -0 is refused too, since the
// 3D arithmetic would turn it into +0 where the planar one keeps it), and
// the tangential histories xi_y are zero (the planar loop never reads them;
// a history carried over with the pair's order reversed is -0).
#include <string>

#include "dem/pair_list.hpp"
#include "dem/particle_state.hpp"

namespace gr::dem {

// Empty if the state keeps the invariant, else which array and index breaks
// it, e.g. "particles/vy at index 12 is -0".
std::string planar_state_violation(const ParticleState& p, const PairList& pairs);

}  // namespace gr::dem
