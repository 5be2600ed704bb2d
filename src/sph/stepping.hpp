// Lesson 03: what every integrator shares (lesson 03's symplectic Euler,
// sph/integrate.hpp, and lesson 05's leap-frog, sph/leapfrog.hpp): the
// state at the particles' new positions, the boundary particles' drift, the
// sound speed's limit on the step, and what a run ends with. How a step is
// checked for a breakdown: sph/breakdown.hpp.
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

// The largest stable step for sound waves: CFL h / max c_s (eq. (4) without
// dt_old), over the real particles.
double cfl_time_step(const Particles& p, double cfl, int threads = 1);

}  // namespace sph
