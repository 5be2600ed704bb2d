// The system headers that every file linking the solver reads (through
// sph/particles.hpp), compiled once per build as a precompiled header
// (CMakeLists.txt, SPH_PRECOMPILED_HEADERS): Eigen's alone are a large part
// of each file's compile. System headers only: each of our files
// still includes what it uses, and builds without this one.
#pragma once

#include <Eigen/Core>

#include <array>
#include <vector>
