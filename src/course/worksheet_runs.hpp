// What the lessons' runs of the worksheet's tube share: the models they run
// (each defined once, in sph/models.hpp) and the times they stop at. (The
// runs themselves: run_worksheet_tube, course/plain_steps.hpp.)
#pragma once

#include <vector>

#include "sph/models.hpp"

namespace sph {

// The times of the worksheet's Figures 2-5: lesson 05 stops at each, and so
// do the runs of lessons 06-09 that are compared with it.
inline const std::vector<double> worksheet_times = {0.025, 0.063, 0.127, 0.2};

}  // namespace sph
