// Scenes: any shock tube, described in a TOML file (scenes/*.toml are the
// presets; `sph run FILE` loads a user's the same way). A scene is a tube
// (its states, where they meet, the particles) and a model (sph/model.hpp),
// which the [physics] table sets key by key; every key is documented in
// scenes/README.md. Loading checks everything before a run starts: a bad
// scene is a SceneError whose message names the file and line (or the
// command-line flag), the key, and what was expected.
#pragma once

#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "scene/limits.hpp"
#include "sph/model.hpp"
#include "sph/models.hpp"   // scene_default_model(), godunov_default_model()
#include "sph/particles.hpp"
#include "sph/shock_tube.hpp"

namespace sph {

struct SceneError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

struct Scene {
    std::string name, description;
    std::string source;          // where it came from, without the machine's folders: "scenes/NAME.toml" or the file's name
    std::filesystem::path file;  // the file read, as opened: only to keep outputs off it, never shown or written
    double t_end = 0.0;
    double x_min = 0.0, x_max = 0.0;
    double x0 = 0.0;             // interface: left for x <= x0
    std::optional<double> x1;    // second interface: middle for x0 < x <= x1
    int n = 0;                   // real particles over the domain
    Layout layout = Layout::equal_spacing;
    GasState left{}, right{};
    std::optional<GasState> middle;
    std::vector<double> outputs; // ascending, the last is t_end
    std::vector<double> outputs_cut;  // ascending: the file's output times after a shorter --t-end, not run to
    Model model;                 // the gas, the boundary and the [physics] table

    // The two-state tube (for the exact solution); meaningless with a middle state.
    ShockTube tube() const { return {x_min, x_max, x0, left, right}; }
    bool has_exact_solution() const { return !middle.has_value(); }
};

// Each member may be left out of a designated initializer, e.g.
// load_scene("worksheet", {.n = 500, .set = {"physics.alpha=0.5"}}).
struct SceneOverrides {
    std::optional<int> n{};
    std::optional<double> t_end{};         // the run's end: the tube stays the scene's (its "auto" domain
                                           // sized for the later of the two ends); outputs after it are cut
    std::vector<std::string> set{};        // "key=value", value in TOML syntax
};

// A preset name (scenes/NAME.toml) or the path of a TOML file.
Scene load_scene(const std::string& name_or_path, const SceneOverrides& overrides = {});

// The presets: (name, description), sorted by name.
std::vector<std::pair<std::string, std::string>> list_presets();

}  // namespace sph
