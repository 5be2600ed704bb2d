// Lesson 05: the worksheet's leap-frog. Velocities live at half steps:
//
//   v^n       ~ v^{n-1/2} + dt/2 a^{n-1}     the velocity the viscosity needs  (9)
//   a^n, deps^n from eqs. (8), (12) at x^n with v^n
//   v^{n+1/2} = v^{n-1/2} + dt a^n                                             (7)
//   eps^{n+1} = eps^n + dt deps^n                                              (11)
//   x^{n+1}   = x^n + dt v^{n+1/2}                                             (13)
//   rho^{n+1} by summation, then P and c_s                                     (6), (5)
//
// starting from v^{-1/2} = v^0 (and a^{-1} = 0, which makes (9) exact at n = 0).
// The time step is eq. (4), dt = min(dt_old, CFL h / max c_s), and the last
// step before an output time is shortened to land on it exactly.
//
// Eq. (9) as printed reads "v^{n+1} = v^{n/2} + dt/2 a^n", which cannot be
// meant literally (a^n needs v^n first); we use the previous acceleration.
#pragma once

#include <limits>
#include <optional>
#include <string>

#include "sph/neighbours.hpp"
#include "sph/particles.hpp"
#include "sph/viscosity.hpp"

namespace sph {

struct LeapFrog {
    double cfl = 0.25;
    double t = 0.0;
    double dt_old = std::numeric_limits<double>::infinity();   // the dt of eq. (4)
    double dt_last = 0.0;                                       // the step just taken
    long steps = 0;
    long max_steps = 10'000'000;   // a guard: a run never hangs
};

// (4)
double worksheet_time_step(const Particles& p, double cfl, double dt_old);

// One step; p.v holds v^{n-1/2} before and v^{n+1/2} after, p.a the latest
// acceleration. On breakdown returns the diagnosis.
std::optional<std::string> leapfrog_step(Particles& p, Pairs& pairs, double dt, double gamma, const Viscosity& visc);

// Steps until clock.t == t_out exactly. p must have rho, P, c_s up to date.
// On breakdown (or the step guard) p is left at the last good state, and the
// diagnosis says when and why.
std::optional<std::string> advance_to(Particles& p, Pairs& pairs, LeapFrog& clock, double t_out, double gamma,
                                      const Viscosity& visc);

// The velocity at the current time, v^n ~ v^{n-1/2} + dt/2 a^{n-1}: the one to plot.
Array velocity_at_time(const Particles& p, const LeapFrog& clock);

}  // namespace sph
