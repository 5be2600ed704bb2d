#include "sph/particles.hpp"

#include <stdexcept>
#include <string>
#include <vector>

#include "sph/kernel.hpp"

namespace sph {

Particles make_particles(const ShockTube& tube, int N, double h_over_dx, Boundary boundary) {
    if (N < 2) throw std::invalid_argument("make_particles: N = " + std::to_string(N) + ", need at least 2");
    if (!(h_over_dx > 0.0)) throw std::invalid_argument("make_particles: h/dx must be positive");
    const double dx = (tube.x_max - tube.x_min) / N;
    Lattice lattice{tube.x_min, tube.x_max, lattice_positions(tube, N), {}, {}, {}};
    for (double xj : lattice.x) {
        const GasState& s = tube.state_at(xj);   // (1), (2)
        lattice.m.push_back(s.rho * dx);          // (3)
        lattice.spacing.push_back(dx);
        lattice.state.push_back(s);
    }
    return make_particles(lattice, h_over_dx, boundary);
}

Particles make_particles(const Lattice& lattice, double h_over_dx, Boundary boundary) {
    const Index N = Index(lattice.x.size());
    const double d_lo = lattice.spacing.front(), d_hi = lattice.spacing.back();
    // Boundary particles k spacings beyond each end, for every k d < 2h:
    // just the ones the end particles' kernels reach.
    int left = 0, right = 0;
    if (boundary == Boundary::fixed) {
        while ((left + 1) * d_lo < kernel_support * h_over_dx * d_lo) ++left;
        while ((right + 1) * d_hi < kernel_support * h_over_dx * d_hi) ++right;
    }
    Particles p;
    const Index n = left + N + right;
    for (Array* a : p.arrays()) a->setZero(n);
    p.Omega.setOnes();
    auto set = [&](Index i, double x, Index from) {
        const GasState& s = lattice.state[std::size_t(from)];
        p.x[i] = x;
        p.m[i] = lattice.m[std::size_t(from)];
        p.h[i] = h_over_dx * lattice.spacing[std::size_t(from)];
        p.rho[i] = s.rho;
        p.v[i] = s.v;
        p.eps[i] = s.eps;
    };
    for (int k = left; k >= 1; --k) set(left - k, lattice.x_lo - (k - 0.5) * d_lo, 0);
    for (Index j = 0; j < N; ++j) set(left + j, lattice.x[std::size_t(j)], j);
    for (int k = 1; k <= right; ++k) set(left + N + k - 1, lattice.x_hi + (k - 0.5) * d_hi, N - 1);
    p.first = left;
    p.last = left + N;
    return p;
}

}  // namespace sph
