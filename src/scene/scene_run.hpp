// Scenes: particles for any scene, and a run of the lesson-05 solver on it,
// stopping at each output time.
#pragma once

#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "sph/errors.hpp"
#include "sph/leapfrog.hpp"
#include "sph/particles.hpp"
#include "sph/riemann.hpp"
#include "scene/scene.hpp"
#include "sph/viscosity.hpp"

namespace sph {

// The scene's real particles (equal spacing: the lessons' lattice with
// m = rho dx; equal mass: each uniform region split into particles of as
// nearly one mass as whole numbers allow, so its density is exact), h =
// h_over_dx times each particle's spacing, and its walls: boundary particles
// for "fixed", ghost machinery for "reflecting" and "periodic".
Particles make_particles(const Scene& scene);

// The exact solution where the scene has one: two states, no vacuum, and no
// wave reaching a wall by t_end. Otherwise nothing.
std::optional<ExactRiemann> exact_solution(const Scene& scene);

struct SceneRun {
    Particles p;            // the last good state
    Array v;                // its velocity at p's time
    double t = 0.0;
    long steps = 0;
    double seconds = 0.0;   // wall time of the stepping, outputs excluded
    std::optional<std::string> stopped;   // the diagnosis, if it broke down
};

// Runs the scene to t_end, calling at_output at each output time and
// after_step after every step (progress, recording). Stops at the first
// breakdown, with SceneRun::stopped saying when, where and a likely remedy.
// threads: OpenMP threads for the step (sph/parallel.hpp); the results are the same for any number.
SceneRun run_scene(const Scene& scene, const std::function<void(const SceneRun&)>& at_output = {},
                   const std::function<void(const Particles&, double t)>& after_step = {}, int threads = 1);

// The same, for runs that have nothing to show if the flow breaks down (the
// lessons): a breakdown throws std::runtime_error with the diagnosis.
SceneRun run_scene_or_throw(const Scene& scene, const std::function<void(const SceneRun&)>& at_output = {});

// What lessons 06-09, their tests and the bench's variants of them set on
// top of the worksheet scene:
//   equal-mass particles: the density jump made by the spacing, not by the
//     masses (a 4:1 mass jump at the contact breaks the grad-h form);
//   h = 1 x m/rho: the M4 sum is exact on a lattice at h/dx = 1, 2, 3, ...
//     (no bias), and 1 is the narrowest;
//   the signal-speed step, and the P dV energy that goes with the grad-h force.
inline const std::vector<std::string> equal_mass_options = {"layout=\"equal_mass\"", "physics.h_over_dx=1",
                                                            "physics.timestep=\"signal\"", "physics.energy=\"pdv\""};
// The same with lesson 06's smoothing: h and rho solved together, grad-h forces.
inline const std::vector<std::string> grad_h_options = [] {
    auto o = equal_mass_options;
    o.push_back("physics.smoothing=\"grad_h\"");
    return o;
}();

// Where the L1 error is measured at time t: the middle 80 % of the tube,
// whose ends move with the end states' velocities ([-0.4, 0.4] for the
// worksheet).
std::pair<double, double> error_window(const Scene& scene, double t);

}  // namespace sph
