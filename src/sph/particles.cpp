#include "sph/particles.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "sph/kernel_reach.hpp"

namespace sph {

std::vector<Region> regions(const ShockTube& tube) {
    return {{tube.x_min, tube.x0, tube.left}, {tube.x0, tube.x_max, tube.right}};
}

Lattice equal_spacing_lattice(const std::vector<Region>& regions, int N) {
    if (N < 2) throw std::invalid_argument("equal_spacing_lattice: N = " + std::to_string(N) + ", need at least 2");
    Lattice lattice;
    lattice.x_lo = regions.front().x_lo;
    lattice.x_hi = regions.back().x_hi;
    const double dx = (lattice.x_hi - lattice.x_lo) / N;
    std::size_t r = 0;
    for (int j = 0; j < N; ++j) {
        const double xj = lattice.x_lo + (j + 0.5) * dx;
        while (r + 1 < regions.size() && xj > regions[r].x_hi) ++r;   // x <= x_hi: still region r
        const GasState& s = regions[r].state;   // (1), (2)
        lattice.x.push_back(xj);
        lattice.m.push_back(s.rho * dx);        // (3)
        lattice.spacing.push_back(dx);
        lattice.state.push_back(s);
    }
    return lattice;
}

Lattice equal_mass_lattice(const std::vector<Region>& regions, int N) {
    Lattice lattice;
    lattice.x_lo = regions.front().x_lo;
    lattice.x_hi = regions.back().x_hi;
    double M = 0.0;
    for (const auto& r : regions) M += r.state.rho * (r.x_hi - r.x_lo);
    int placed = 0;
    for (std::size_t k = 0; k < regions.size(); ++k) {
        const auto& r = regions[k];
        const int n_r = k + 1 == regions.size()
                            ? N - placed
                            : std::max(1, int(std::lround(N * r.state.rho * (r.x_hi - r.x_lo) / M)));
        const double d = (r.x_hi - r.x_lo) / n_r;
        for (int j = 0; j < n_r; ++j) {
            lattice.x.push_back(r.x_lo + (j + 0.5) * d);
            lattice.m.push_back(r.state.rho * d);   // (3), with this region's spacing
            lattice.spacing.push_back(d);
            lattice.state.push_back(r.state);
        }
        placed += n_r;
    }
    return lattice;
}

Lattice lattice(const std::vector<Region>& regions, int N, Layout layout) {
    return layout == Layout::equal_mass ? equal_mass_lattice(regions, N) : equal_spacing_lattice(regions, N);
}

Particles make_particles(const Lattice& lattice, const Model& model) {
    const double h_over_dx = model.h_over_dx;
    if (!(h_over_dx > 0.0)) throw std::invalid_argument("make_particles: h/dx must be positive");
    const Index N = Index(lattice.x.size());
    const double d_lo = lattice.spacing.front(), d_hi = lattice.spacing.back();
    // Boundary particles k spacings beyond each end, for every k d < 2h:
    // just the ones the end particles' kernels reach.
    int left = 0, right = 0;
    if (model.boundary == Boundary::fixed) {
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
    p.x_lo = lattice.x_lo;
    p.x_hi = lattice.x_hi;
    return p;
}

Particles make_particles(const ShockTube& tube, int N, const Model& model) {
    return make_particles(equal_spacing_lattice(regions(tube), N), model);
}

}  // namespace sph
