// Lesson 03: what a step is made of, and the two ways of making it.
//
// The integrators (sph/integrate.hpp, sph/leapfrog.hpp) keep the clock, land
// on the output times, keep the boundary particles and ghosts in step and
// catch a breakdown. The sums and the updates of each step come from a
// Steps, of which there are two:
//
//   fast_steps():  the solver's own loops, vectorised and threaded
//                  (sph/density.cpp, sph/forces.cpp, ...): what `sph`, its
//                  report and its bench run;
//   plain_steps(): the lessons' plain functions, one per equation
//                  (lessons/NN_topic/*.cpp, put together in
//                  src/course/plain_steps.hpp): what the lesson programs run.
//
// The lesson tests hold the two equal for every option of the model.
#pragma once

#include <functional>

#include "sph/model.hpp"
#include "sph/neighbours.hpp"
#include "sph/particles.hpp"
#include "sph/smoothing_length.hpp"

namespace sph {

// What an integrator's update asks of the sums, at the particles' current
// positions. The integrators make it for each step.
struct Sums {
    // p.a and p.deps from eqs. (8) and (12), with the velocities v_n (and
    // what later lessons add: the switch's alpha_i one step on).
    std::function<void(Particles& p, const Array& v_n)> forces;
    // rho, then P and c_s, at the particles' new positions (the boundary
    // particles moved along first).
    std::function<void(Particles& p)> density;
};

struct Steps {
    virtual ~Steps() = default;
    // Lesson 02: rho_i = sum_j m_j W(x_i - x_j, h_i) at the current h, over
    // `pairs` (found with these positions and h); boundary particles keep theirs.
    virtual void summation_density(Particles& p, const Model& model, Pairs& pairs) const = 0;
    // Lesson 06: h, rho and Omega of the real particles solved together;
    // `pairs` was found with the h before the solve.
    virtual SmoothingStats solve_smoothing_lengths(Particles& p, const Model& model, Pairs& pairs) const = 0;
    // Lesson 03: P and c_s of every particle from rho and eps, eqs. (6), (5).
    virtual void equation_of_state(Particles& p, const Model& model) const = 0;
    // Lessons 03-10: p.a, p.deps (and p.div_v) from eqs. (8) and (12) and
    // what later lessons add; the boundary particles held.
    virtual void forces(Particles& p, const Model& model, Pairs& pairs, const Array& v_n) const = 0;
    // Lesson 08: each real particle's alpha_i one step of dt on, from p.div_v.
    virtual void viscosity_switch(Particles& p, const Model& model, double dt) const = 0;
    // Lesson 05: eq. (4), dt = min(dt_old, CFL h / max c_s).
    virtual double time_step(const Particles& p, const Model& model, double dt_old) const = 0;
    // Lesson 03: one step of symplectic Euler: the forces, then v += dt a,
    // x += dt v, eps += dt deps (11) for the real particles, then the density.
    virtual void symplectic_euler(Particles& p, const Model& model, double dt, const Sums& sums) const = 0;
    // Lesson 05: one step of the leap-frog: (9), the forces at x^n with v^n,
    // (7), (11), (13) for the real particles, then the density at x^{n+1}.
    virtual void leapfrog(Particles& p, const Model& model, double dt, const Sums& sums) const = 0;
};

// The solver's loops.
const Steps& fast_steps();

}  // namespace sph
