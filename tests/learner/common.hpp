// What the learner's checks of lessons 03-05 share: hand-built particles,
// a stand-in for the sums that records how an update calls it, and the
// worksheet's runs with the learner's functions.
#pragma once

#include <cmath>
#include <string>
#include <vector>

#include "judge.hpp"
#include "sph/integrate.hpp"
#include "sph/model.hpp"
#include "sph/particles.hpp"
#include "sph/steps.hpp"

namespace sph::judge {

// n particles with every array sized and zero; [first, last) real.
Particles blank(Index n, Index first, Index last);

// A stand-in for the sums of a step: forces(p, v_n) sets, for the real
// particles, a = A(x) and deps = D(x) (smooth and unlike each other, so
// that an update that takes the rate at the wrong place shows), and 0 for
// the others; density(p) sets rho = 1, P = 1 and c_s = 1. Both record
// when, where and with what they were called.
struct StandIn {
    static double A(double x) { return 2.0 + std::sin(5.0 * x); }
    static double D(double x) { return 1.0 + 3.0 * x * x; }
    struct ForcesCall {
        Array x, v_n;
        int density_calls_before = 0;
    };
    std::vector<ForcesCall> forces_calls;
    std::vector<Array> density_x;   // x at each call of density
    Sums sums();
};

// The figures of a double in a message.
std::string list(const Array& a, Index begin, Index end);

}  // namespace sph::judge
