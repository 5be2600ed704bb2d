// The four-panel figure of a run's state (rho, v, P, eps), the one figure
// that `sph run` draws for --png, for each --out time and for a breakdown.
#pragma once

#include <filesystem>
#include <string>

#include "reference.hpp"
#include "scene/scene.hpp"
#include "scene/scene_run.hpp"
#include "sph/riemann.hpp"

namespace sph_cli {

// Draws `run` into `png`, with the exact solution where there is one and
// the reference's line where one is given; `note` goes after the title's
// time (" (last good state)").
void four_panels(const sph::Scene& sc, const sph::Run& run, const sph::ExactRiemann* exact,
                 const std::filesystem::path& png, const std::string& note, const Reference* ref = nullptr);

}  // namespace sph_cli
