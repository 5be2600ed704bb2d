// Scenes: the particles of a scene, its exact solution, and a run of the
// lesson-05 leap-frog on it with the scene's model, stopping at each output
// time.
#pragma once

#include <functional>
#include <optional>
#include <utility>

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

// What a run of the scene will cost, known before it starts: its steps to
// t_end at the time step its waves allow (each state's and each interface's
// star state: h over the signal speed, the sound speed plus twice the
// velocity jump of a shock), and the time at the speed report's cost per
// particle-step on one thread (figures/speed_vs_error.md). An estimate: a
// later collision of waves (blast_waves) shortens the steps further.
struct RunEstimate {
    double steps = 0;                  // to t_end, at most the step limit
    bool reaches_step_limit = false;   // the estimate passes physics.max_steps: the run would stop there (exit 3)
    double particle_steps = 0;         // steps x real particles
    double ns_per_particle_step = 0;   // the cost assumed
    double seconds = 0;
};
RunEstimate estimate_run(const Scene& scene);

// Runs the scene to t_end (sph::run_leapfrog, or lesson 12's
// sph::run_meshless for scheme = "mfm"), calling at_output at each
// output time and after_step after every step (progress, recording). Stops
// at the first breakdown, with Run::stopped saying when, where and a likely
// remedy.
Run run_scene(const Scene& scene, const std::function<void(const Run&)>& at_output = {},
              const std::function<void(const Particles&, double t)>& after_step = {});

// Where the L1 error is measured at time t: the middle 80 % of the tube,
// whose ends move with the end states' velocities ([-0.4, 0.4] for the
// worksheet).
std::pair<double, double> error_window(const Scene& scene, double t);

}  // namespace sph
