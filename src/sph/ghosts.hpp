// Scenes: walls made of ghost particles (the `boundary` key of a scene).
//
//   reflecting: each real particle within reach of a wall has a mirror image
//               behind it, with the same density and energy and the opposite
//               velocity. Pressure pushes back and approaching images feel
//               viscosity, so the wall is impermeable: a closed tube.
//   periodic:   the particles near one end reappear, shifted by the tube's
//               length, beyond the other end, and a particle leaving at one
//               end comes back at the other: a ring.
//
// The ghosts are rebuilt from the real particles at every step; they are
// never integrated.
#pragma once

#include "sph/particles.hpp"

namespace sph {

// Positions, velocities, masses and smoothing lengths of the ghosts from the
// real particles (and, for periodic ends, wraps particles that left).
void rebuild_ghosts(Particles& p);

// Density, energy, pressure and sound speed of the ghosts from their sources.
void copy_state_to_ghosts(Particles& p);

// Accelerations of the ghosts from their sources (for eq. (9)'s estimate).
void copy_acceleration_to_ghosts(Particles& p);

}  // namespace sph
