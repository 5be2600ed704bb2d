// A correct version of lesson 02's sum, written otherwise: every particle j
// for every real particle i, as the sum is written, without the neighbour
// list (O(N^2): far pairs add zero). The learner's checks must pass it.
#include "lessons/02_density/density.hpp"

namespace sph::plain {

void summation_density(Particles& p, const std::vector<Pair>& /*pairs*/, KernelFunction W) {
    for (Index i = p.first; i < p.last; ++i) {
        double rho_i = 0.0;
        for (Index j = 0; j < p.size(); ++j) rho_i += p.m[j] * W(p.x[i] - p.x[j], p.h[i]);
        p.rho[i] = rho_i;
    }
}

}  // namespace sph::plain
