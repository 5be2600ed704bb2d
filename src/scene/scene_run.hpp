// Scenes: the particles of a scene, its exact solution, and a run of the
// lesson-05 leap-frog on it with the scene's model, stopping at each output
// time.
#pragma once

#include <chrono>
#include <functional>
#include <optional>
#include <utility>
#include <vector>

#include "scene/scene.hpp"
#include "sph/leapfrog.hpp"
#include "sph/particles.hpp"
#include "sph/riemann.hpp"

namespace sph {

// The scene's uniform stretches, left to right: left, (middle,) right.
std::vector<Region> regions(const Scene& scene);

// The scene's real particles (equal spacing: the lessons' lattice with
// m = rho dx; equal mass: each uniform region split into particles of as
// nearly one mass as whole numbers allow, so its density is exact), h =
// h_over_dx times each particle's spacing, and its boundary: boundary
// particles for "fixed", ghosts for "reflecting" and "periodic".
Particles make_particles(const Scene& scene);

// The exact solution where the scene has one: two states, no vacuum, and no
// wave reaching a wall by t_end. Otherwise nothing.
std::optional<ExactRiemann> exact_solution(const Scene& scene);

// Whether an exact solution gives a finite state with positive density at
// every speed: not where its star state underflows (two rarefactions all
// but making vacuum), which a scene then treats as vacuum, with no exact
// solution.
bool exact_is_finite(const ExactRiemann& exact);

// What a run of the scene will cost. Its steps are estimated before it
// starts: to t_end at the time step its waves allow (each state's and each
// interface's star state: h over the signal speed, the sound speed plus
// twice the velocity jump of a shock); a later collision of waves
// (blast_waves) shortens the steps further. Its time cannot be: the cost of
// a particle-step differs with the machine, the build, the threads, the
// physics, N and, as the waves spread, with time; RunTimer measures it.
struct RunEstimate {
    double steps = 0;                  // to t_end, at most the step limit
    bool reaches_step_limit = false;   // the estimate passes physics.max_steps: the run would stop there (exit 3)
    double particle_steps = 0;         // steps x real particles
    // From RunTimer::estimate (0 from estimate_run):
    long timed_steps = 0;              // the run's steps when the time was estimated
    bool run_over = false;             // ... all of them: the time is the time it took
    int pilot_n = 0;                   // the pilot's particles (0: none)
    double ns_per_particle_step = 0;   // the wall time a particle-step takes in the rest of the run
    double seconds = 0;                // the run's wall time: so far, and the rest of its steps
};
RunEstimate estimate_run(const Scene& scene);

// The wall time a run takes, measured where it runs (the machine, the
// build, the threads, the physics, N), not assumed:
//  - a pilot: the scene at half its particles (32 to 250), before the run.
//    A run of N particles to t is, until its waves reach an end or each
//    other, the run of n to t N / n magnified (a Riemann problem has no
//    length of its own, and h scales with the spacing), so the pilot gives
//    the run's first steps exactly, in number and in how much dearer a
//    step is where particles lie between waves (Newton's iterations for h,
//    the Riemann solver's, more neighbours); after that, the flow at the
//    same time, with N / n steps for each of the pilot's and the same share
//    of particles between waves (estimate_run's steps where the pilot did
//    not get so far);
//  - the run's own first steps, kept (they are the run's): the median CPU
//    time of those after the first (which pays for touching the arrays for
//    the first time) on the thread that steps, so that a step another
//    program delayed does not count;
//  - the share of the CPU that thread had from the pilot's start on, which
//    turns CPU time into wall time on a machine that others use too.
// The estimate: the run's wall time so far, plus its remaining steps at the
// cost of its timed ones, made dearer as the pilot's were, over that share.
class RunTimer {
public:
    // Runs the pilot (none for 32 particles or fewer, or where not asked for:
    // no estimate is to be made, only the steps counted).
    explicit RunTimer(const Scene& scene, bool pilot = true);
    void start();                            // the run's start: just before run_scene, its particles made
    // After every step; true at the step that makes the estimate ready
    // (once): two steps after the first that took 20 ms of CPU between
    // them, or three and at least 2 % of the estimated steps.
    bool step_done();
    // The estimate from what is timed so far, ready or not (an output time
    // or the end that comes first decides on fewer steps); run_over: the
    // run has ended, and its time is the time it took.
    RunEstimate estimate(bool run_over = false) const;

private:
    using clock = std::chrono::steady_clock;
    // The steps at N and a step's cost over the cost of the steps the run
    // was timed on.
    struct Rest { double steps, growth; };
    Rest rest() const;
    RunEstimate steps_;   // estimate_run's
    int n_;
    double t_end_;
    long max_steps_;
    int pilot_n_ = 0;
    double k_ = 1, similar_ = 0;               // N over the pilot's n; its time while self-similar
    std::vector<double> pilot_cpu_, pilot_t_;  // its steps' CPU times, and the times they reached
    clock::time_point made_, started_, last_;  // the timer made (the pilot's start), the run's start, its last step
    double cpu_made_ = 0, cpu_last_ = 0;       // CPU time of this thread then
    long done_ = 0;
    bool ready_ = false;
    std::vector<double> cpu_steps_;   // each step's CPU time after the first, until ready
};

// Runs the scene to t_end (sph::run_leapfrog, or lesson 12's
// sph::run_meshless for scheme = "mfm"), calling at_output at each
// output time and after_step after every step (progress, recording). Stops
// at the first breakdown, with Run::stopped saying when, where and a likely
// remedy.
Run run_scene(const Scene& scene, const std::function<void(const Run&)>& at_output = {},
              const std::function<void(const Particles&, double t)>& after_step = {});
// The same from particles already made (make_particles(scene)).
Run run_scene(const Scene& scene, const Particles& start, const std::function<void(const Run&)>& at_output = {},
              const std::function<void(const Particles&, double t)>& after_step = {});

// Where the L1 error is measured at time t: the middle 80 % of the tube,
// whose ends move with the end states' velocities ([-0.4, 0.4] for the
// worksheet).
std::pair<double, double> error_window(const Scene& scene, double t);

}  // namespace sph
