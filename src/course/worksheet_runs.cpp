#include "course/worksheet_runs.hpp"

#include <stdexcept>

#include "sph/leapfrog.hpp"
#include "sph/shock_tube.hpp"

namespace sph {

Run run_worksheet_tube(const Model& model, int N, Layout layout, const std::function<void(const Run&)>& at_output) {
    const Run run = run_leapfrog(make_particles(lattice(regions(worksheet_tube), N, layout), model), model,
                                 worksheet_times, at_output);
    if (run.stopped) throw std::runtime_error(*run.stopped);
    return run;
}

}  // namespace sph
