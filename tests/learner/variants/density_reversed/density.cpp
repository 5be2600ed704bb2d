// A correct version of lesson 02's sum, written otherwise: the new
// densities gathered in an array of their own, the pairs taken from the
// last to the first, each particle's own mass added last, and the real
// particles' copied back. The learner's checks must pass it.
#include "lessons/02_density/density.hpp"

namespace sph::plain {

void summation_density(Particles& p, const std::vector<Pair>& pairs, KernelFunction W) {
    Array sum = Array::Zero(p.size());
    for (auto k = pairs.rbegin(); k != pairs.rend(); ++k) {
        const Index i = k->i, j = k->j;
        sum[i] += p.m[j] * W(p.x[j] - p.x[i], p.h[i]);
        sum[j] += p.m[i] * W(p.x[j] - p.x[i], p.h[j]);
    }
    for (Index i = p.first; i < p.last; ++i) p.rho[i] = sum[i] + p.m[i] * W(0.0, p.h[i]);
}

}  // namespace sph::plain
