// Scenes: any shock tube, described in a TOML file (scenes/*.toml are the
// presets; `sph run FILE` loads a user's the same way). Every key is
// documented in scenes/README.md. Loading validates everything before a run
// starts: a bad scene is a SceneError whose message names the file and line
// (or the command-line flag), the key, and what was expected.
#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "sph/kernels.hpp"
#include "sph/shock_tube.hpp"

namespace sph {

struct SceneError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

enum class Layout { equal_spacing, equal_mass };
enum class Walls { fixed, reflecting, periodic };
enum class TimeStep { sound, signal };
// physics.smoothing: how h is found (scenes/README.md).
//   adaptive: h = h_over_dx m/rho, from two passes of the density sum a step;
//   lagged:   the same from the step before's density (one sum a step);
//   fixed:    h_over_dx times the initial spacing for ever (the worksheet's);
//   grad_h:   h and rho solved together by Newton-Raphson, grad-h forces (lesson 06).
enum class Smoothing { adaptive, lagged, fixed, grad_h };

struct Physics {
    double alpha = 1.0;          // Monaghan viscosity, linear term
    double beta = 2.0;           // ... quadratic term
    double cfl = 0.25;
    double h_over_dx = 2.0;      // h = h_over_dx x the initial local spacing m/rho
    TimeStep timestep = TimeStep::signal;
    bool pdv_energy = true;      // energy = "pdv" (default) or "symmetric" (eq. (12))
    long max_steps = 10'000'000; // the guard against a run that never ends
    Smoothing smoothing = Smoothing::adaptive;
    double conductivity = 0.0;   // alpha_u of the artificial conductivity (lesson 07), 0: off
    bool viscosity_switch = false;   // each particle's alpha between alpha_min and alpha (lesson 08)
    double alpha_min = 0.1;
    Kernel kernel = Kernel::m4;  // kernel = "m4" (eq. (10)) or "wendland_c2" (lesson 09)
};

struct Scene {
    std::string name, description;
    std::string source;          // the file it came from
    double gamma = 1.4;
    double t_end = 0.0;
    bool auto_domain = false;
    double x_min = 0.0, x_max = 0.0;
    double x0 = 0.0;             // interface: left for x <= x0
    std::optional<double> x1;    // second interface: middle for x0 < x <= x1
    int n = 0;                   // real particles over the domain
    Layout layout = Layout::equal_spacing;
    GasState left{}, right{};
    std::optional<GasState> middle;
    std::vector<double> outputs; // ascending, the last is t_end
    Walls boundary = Walls::fixed;
    Physics physics;

    // The two-state tube (for the exact solution); meaningless with a middle state.
    ShockTube tube() const { return {x_min, x_max, x0, gamma, left, right}; }
    bool has_exact_solution() const { return !middle.has_value(); }
};

constexpr int max_particles = 1'000'000;

// Each member may be left out of a designated initializer, e.g.
// load_scene("worksheet", {.n = 500, .set = {"physics.alpha=0.5"}}).
struct SceneOverrides {
    std::optional<int> n{};
    std::optional<double> t_end{};         // outputs after it are dropped
    std::vector<std::string> set{};        // "key=value", value in TOML syntax
};

// A preset name (scenes/NAME.toml) or the path of a TOML file.
Scene load_scene(const std::string& name_or_path, const SceneOverrides& overrides = {});

// The presets: (name, description), sorted by name.
std::vector<std::pair<std::string, std::string>> list_presets();

}  // namespace sph
