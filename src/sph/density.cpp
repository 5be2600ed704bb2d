#include "sph/density.hpp"

#include "sph/kernel.hpp"

namespace sph {

void summation_density(Particles& p, const Pairs& pairs) {
    Array rho(p.size());
    for (Index i = 0; i < p.size(); ++i) rho[i] = p.m[i] * W(0.0, p.h[i]);   // self
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const Index i = pairs.i[k], j = pairs.j[k];
        const double x_ij = p.x[i] - p.x[j];
        rho[i] += p.m[j] * W(x_ij, p.h[i]);
        rho[j] += p.m[i] * W(x_ij, p.h[j]);
    }
    p.rho.segment(p.first, p.real_count()) = rho.segment(p.first, p.real_count());
}

}  // namespace sph
