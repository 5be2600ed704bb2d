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

#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "sph/model.hpp"
#include "sph/neighbours.hpp"
#include "sph/particles.hpp"
#include "sph/stepping.hpp"
#include "sph/steps.hpp"

namespace sph {

// Where a leap-frog run is in time: the clock, which the steps advance.
struct LeapFrog {
    double t = 0.0;
    double dt_old = std::numeric_limits<double>::infinity();   // the dt of eq. (4)
    double dt_last = 0.0;                                       // the step just taken
    long steps = 0;
    SmoothingStats h_work;   // lesson 06's solve for h, summed over the steps
};

// (4)
double worksheet_time_step(const Particles& p, double cfl, double dt_old, int threads = 1);

// The hard cases' step (Model::time_step = signal), for fast flows and
// strong shocks, where eq. (4), which sees only the sound speed, is not
// enough: the smallest over real particles of
//   CFL h_i / v_sig,i   with v_sig,i = max_j (c_ij + 2 max(0, -w_ij)),
//   w_ij = v_ij x_ij / |x_ij| (the speed at which i and j approach),
// of CFL sqrt(h_i / |a_i|), and of CFL eps_i / |deps_i| where the particle
// cools (so that no step takes more heat than a fraction of what there is).
// At rest v_sig = c_s, the step of (4); the factor 2 on the approach speed is
// the weight beta = 2 gives it in Pi_ij. (pairs lends its scratch arrays.)
double signal_time_step(const Particles& p, Pairs& pairs, const Array& v, double cfl);

// One step; p.v holds v^{n-1/2} before and v^{n+1/2} after, p.a the latest
// acceleration, p.deps the latest d eps/dt. On breakdown returns the diagnosis.
// Lesson 08 adds the switch (model.viscosity_switch), whose alpha_i step
// after the forces. dt_before is the step before this one (0 for the first):
// the trapezoid energy update (Model::energy_update) corrects that step's eps.
// h_work, if given, adds up lesson 06's solve for h.
// steps: whose sums and updates (sph/steps.hpp).
std::optional<Breakdown> leapfrog_step(Particles& p, const Model& model, Pairs& pairs, double dt,
                                       double dt_before = 0.0, SmoothingStats* h_work = nullptr,
                                       const Steps& steps = fast_steps());

// Steps until clock.t == t_out exactly, each step's length from the model
// (eq. (4) or the signal step). p must have rho, P, c_s up to date. On
// breakdown p and clock.t go back to the last good state kept (at most 32
// steps earlier), and the diagnosis says when and why. after_step, if given,
// sees every step (progress, recording).
std::optional<Breakdown> advance_to(Particles& p, const Model& model, Pairs& pairs, LeapFrog& clock, double t_out,
                                    const std::function<void(const Particles&, const LeapFrog&)>& after_step = {},
                                    const Steps& steps = fast_steps());

// The velocity at the current time, v^n ~ v^{n-1/2} + dt/2 a^{n-1}: the one to plot.
Array velocity_at_time(const Particles& p, const LeapFrog& clock);

// A whole run: the density of `start` (its h as the model finds it), the
// switch's start when it is on, then the leap-frog to each of the output
// times (ascending; the last is the end time), calling at_output at each and
// after_step after every step. Stops at the first breakdown, in the last
// good state, with Run::stopped saying when and why.
Run run_leapfrog(const Particles& start, const Model& model, const std::vector<double>& outputs,
                 const std::function<void(const Run&)>& at_output = {},
                 const std::function<void(const Particles&, double t)>& after_step = {},
                 const Steps& steps = fast_steps());

}  // namespace sph
