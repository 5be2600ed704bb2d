// Lesson 03: moving the particles. The simplest integrator that works for
// SPH, symplectic Euler with one fixed step:
//
//   v^{n+1}   = v^n   + dt a^n
//   x^{n+1}   = x^n   + dt v^{n+1}
//   eps^{n+1} = eps^n + dt deps^n                                           (11)
//
// then rho, P and c_s at the new positions. Lesson 05 replaces it with the
// worksheet's leap-frog. Both stop cleanly when the flow breaks down.
//
// Each function takes the Steps whose sums and updates it runs
// (sph/steps.hpp): the solver's fast loops unless told otherwise; the lesson
// programs pass the lessons' plain functions (src/course/plain_steps.hpp).
#pragma once

#include <optional>

#include "sph/breakdown.hpp"
#include "sph/model.hpp"
#include "sph/neighbours.hpp"
#include "sph/particles.hpp"
#include "sph/stepping.hpp"
#include "sph/steps.hpp"

namespace sph {

// One step; on breakdown returns the diagnosis (sph/breakdown.hpp), and p
// holds the broken state.
std::optional<Breakdown> symplectic_euler_step(Particles& p, const Model& model, Pairs& pairs, double dt,
                                               const Steps& steps = fast_steps());

// Steps of symplectic Euler from `start` at t = 0 (rho, P, c_s up to date)
// until t_end, with dt shortened so that a whole number of steps lands on
// t_end. If the flow breaks down, the run ends in the last good state and
// Run::stopped says when and why.
Run run_symplectic_euler(const Particles& start, const Model& model, double dt, double t_end,
                         const Steps& steps = fast_steps());

}  // namespace sph
