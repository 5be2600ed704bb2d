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
#include <string>

#include "sph/breakdown.hpp"
#include "sph/model.hpp"
#include "sph/neighbours.hpp"
#include "sph/particles.hpp"
#include "sph/smoothing_length.hpp"
#include "sph/steps.hpp"

namespace sph {

// rho (summation), P and c_s at the current positions, with h as the model
// finds it (lesson 06 and the hard cases let it follow the density), into
// pairs (no allocation once sized). Returns the work of lesson 06's solve
// for h (nothing for the other models).
SmoothingStats update_density(Particles& p, const Model& model, Pairs& pairs, const Steps& steps = fast_steps());
// The same, returning the pairs.
Pairs update_density(Particles& p, const Model& model, const Steps& steps = fast_steps());

// Boundary particles keep their state, and so their velocity: they move with
// it as the undisturbed gas beyond the ends would (at rest in the lessons).
void drift_boundary_particles(Particles& p, const Model& model, double dt);

// One step; on breakdown returns the diagnosis (sph/breakdown.hpp), and p
// holds the broken state.
std::optional<Breakdown> symplectic_euler_step(Particles& p, const Model& model, Pairs& pairs, double dt,
                                               const Steps& steps = fast_steps());

// What a run ends with.
struct Run {
    Particles p;            // the last good state: at the end time, or before the flow broke down
    Array v;                // the velocity at time t (the leap-frog keeps p.v half a step away)
    double t = 0.0;
    long steps = 0;
    double seconds = 0.0;   // wall time of the stepping
    SmoothingStats h_work;  // lesson 06's solve for h over all steps (not the start's)
    // Why the run stopped before its end time, if it did: what broke, where
    // and when, and the sentence that says so (to which a scene adds advice,
    // sph/scene_run.cpp).
    std::optional<Breakdown> why_stopped;
    std::optional<std::string> stopped;
    void stop(const Breakdown& why) {
        why_stopped = why;
        stopped = why.message();
    }
};

// Steps of symplectic Euler from `start` at t = 0 (rho, P, c_s up to date)
// until t_end, with dt shortened so that a whole number of steps lands on
// t_end. If the flow breaks down, the run ends in the last good state and
// Run::stopped says when and why.
Run run_symplectic_euler(const Particles& start, const Model& model, double dt, double t_end,
                         const Steps& steps = fast_steps());

// The largest stable step for sound waves: CFL h / max c_s (eq. (4) without
// dt_old), over the real particles.
double cfl_time_step(const Particles& p, double cfl, int threads = 1);

}  // namespace sph
