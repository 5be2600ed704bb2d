// Lesson 02: summation density over the neighbour list. The sum of lesson
// 01's interpolant, taken at the particles themselves:
//
//   rho_i = sum_j m_j W(x_i - x_j, h_i),
//
// the particle's own mass included. The kernel is zero from 2h on, so only
// the neighbours within reach add anything: the neighbour search (src/sph/
// neighbours.hpp) lists each such pair once, and each adds to both of its
// particles. The real particles' densities are summed; the boundary
// particles keep the density of the gas they stand for.
#include "lessons/02_density/density.hpp"

#include "lessons/01_kernel/not_written.hpp"

namespace sph::plain {

void summation_density(Particles& p, const std::vector<Pair>& pairs, KernelFunction W) {
    // BEGIN SOLUTION: summation_density, rho_i = sum_j m_j W(x_i - x_j, h_i)
    // HINT: start each real particle at its own term, m_i W(0, h_i); then each pair (i, j) adds m_j W(x_ij, h_i)
    // HINT: to rho_i and m_i W(x_ij, h_j) to rho_j, each only if that particle is real (p.is_real).
    for (Index i = p.first; i < p.last; ++i) p.rho[i] = p.m[i] * W(0.0, p.h[i]);   // j = i
    for (const auto [i, j] : pairs) {
        const double x_ij = p.x[i] - p.x[j];
        if (p.is_real(i)) p.rho[i] += p.m[j] * W(x_ij, p.h[i]);
        if (p.is_real(j)) p.rho[j] += p.m[i] * W(x_ij, p.h[j]);   // W is even: W(x_ji) = W(x_ij)
    }
    // END SOLUTION
}

}  // namespace sph::plain
