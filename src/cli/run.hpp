// `sph run`: one scene run to its end, its outputs checked before it starts
// and written as it goes, and a one-line summary.
#pragma once

#include <optional>
#include <string>

#include "scene/scene.hpp"

namespace sph_cli {

// The flags of a run, as given (an option not given is nullopt; one given
// as "" is bad input, not the same as leaving it out).
struct RunFlags {
    std::optional<std::string> out_dir, csv, png, reference;
    bool quiet = false, yes = false;
    int threads = 1;
};

// Loads the scene, refuses (BadInput) outputs that clash with each other or
// with the run's inputs, cannot be written, or pass the limits without
// --yes; then runs it. Returns the exit status: 0, or 3 where the flow broke
// down.
int run_command(const std::string& scene_name, const sph::SceneOverrides& overrides, const RunFlags& flags);

}  // namespace sph_cli
