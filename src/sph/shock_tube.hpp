// Lesson 01: the problem. A shock tube is two uniform gas states side by side,
// separated at x0; the worksheet's, at rest, is eqs. (1) and (2). The gas law
// (gamma) is the model's (sph/model.hpp).
#pragma once

#include <vector>

namespace sph {

struct GasState {
    double rho;   // density
    double v;     // velocity
    double eps;   // specific internal energy
};

struct ShockTube {
    double x_min, x_max;  // the tube
    double x0;            // the interface: x <= x0 is left
    GasState left, right;

    const GasState& state_at(double x) const { return x <= x0 ? left : right; }
};

// The worksheet's tube. With gamma = 1.4 (not printed in the source) the
// pressures are P = 1 on the left and 0.1795 on the right, the classic SPH
// shock tube.
inline constexpr ShockTube worksheet_tube{
    -0.5, 0.5, 0.0,
    {1.0, 0.0, 2.5},      // (1), (2) for x <= 0
    {0.25, 0.0, 1.795},   // (1), (2) for x > 0
};

// N particles evenly spaced on the tube, at the centres of N equal cells:
// x_j = x_min + (j + 1/2) dx. No particle sits on the interface, so "x <= 0"
// never has to decide a tie, and with N even half the particles are left.
inline std::vector<double> lattice_positions(const ShockTube& tube, int N) {
    const double dx = (tube.x_max - tube.x_min) / N;
    std::vector<double> x(N);
    for (int j = 0; j < N; ++j) x[j] = tube.x_min + (j + 0.5) * dx;
    return x;
}

}  // namespace sph
