// The hard cases: walls made of ghost particles (Model::boundary, the
// `boundary` key of a scene).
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

#include "sph/model.hpp"
#include "sph/particles.hpp"

namespace sph {

// Does this boundary have ghosts? (none and fixed do not.)
inline bool has_ghosts(Boundary b) { return b == Boundary::reflecting || b == Boundary::periodic; }

// Positions, velocities, masses and smoothing lengths of the ghosts from the
// real particles (and, for periodic ends, wraps particles that left). Does
// nothing for a boundary without ghosts. Where every ghost has the source it
// had, they are written in place (no allocation: the usual case, a step or
// one of lesson 06's passes for h); else all the particles are copied anew.
void rebuild_ghosts(Particles& p, Boundary boundary);

// Density, energy, pressure and sound speed of the ghosts from their sources.
void copy_state_to_ghosts(Particles& p, Boundary boundary);

// Accelerations of the ghosts from their sources (for eq. (9)'s estimate).
void copy_acceleration_to_ghosts(Particles& p, Boundary boundary);

}  // namespace sph
