#include "sph/density.hpp"

#include <algorithm>
#include <vector>

#include "sph/kernel.hpp"

namespace sph {

void summation_density(Particles& p, const Pairs& pairs) {
    // Boundary particles keep their density: remember theirs, sum for all,
    // put theirs back (they are few, so this costs nothing).
    const std::vector<double> left(p.rho.data(), p.rho.data() + p.first);
    const std::vector<double> right(p.rho.data() + p.last, p.rho.data() + p.size());
    Array& rho = p.rho;
    for (Index i = 0; i < p.size(); ++i) rho[i] = p.m[i] * W(0.0, p.h[i]);   // self
    for (std::size_t k = 0; k < pairs.size(); ++k) {
        const Index i = pairs.i[k], j = pairs.j[k];
        const double x_ij = p.x[i] - p.x[j];
        if (p.h[i] == p.h[j]) {   // one kernel value serves both (always so with fixed h)
            const double W_ij = W(x_ij, p.h[i]);
            rho[i] += p.m[j] * W_ij;
            rho[j] += p.m[i] * W_ij;
        } else {
            rho[i] += p.m[j] * W(x_ij, p.h[i]);
            rho[j] += p.m[i] * W(x_ij, p.h[j]);
        }
    }
    std::copy(left.begin(), left.end(), rho.data());
    std::copy(right.begin(), right.end(), rho.data() + p.last);
}

}  // namespace sph
