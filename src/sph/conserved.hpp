// Lesson 03: what the pair loop conserves. Summed over the real particles:
// momentum sum m v and energy sum m (v^2 / 2 + eps).
#pragma once

#include "sph/particles.hpp"

namespace sph {

inline double total_momentum(const Particles& p, const Array& v) {
    return (p.m * v).segment(p.first, p.real_count()).sum();
}

inline double total_energy(const Particles& p, const Array& v) {
    return (p.m * (0.5 * v * v + p.eps)).segment(p.first, p.real_count()).sum();
}

}  // namespace sph
