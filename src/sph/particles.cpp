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
    const double h = h_over_dx * dx;
    // Boundary particles k dx beyond the last real one, for every k dx < 2h:
    // just the ones the end particles' kernels reach.
    int layer = 0;
    if (boundary == Boundary::fixed)
        while ((layer + 1) * dx < kernel_support * h) ++layer;
    std::vector<double> x;
    for (int k = layer; k >= 1; --k) x.push_back(tube.x_min + (0.5 - k) * dx);
    for (double xj : lattice_positions(tube, N)) x.push_back(xj);
    for (int k = 1; k <= layer; ++k) x.push_back(tube.x_max + (k - 0.5) * dx);

    Particles p;
    const Index n = Index(x.size());
    p.x = Eigen::Map<const Array>(x.data(), n);
    p.v = Array::Zero(n);
    p.m.resize(n);
    p.rho.resize(n);
    p.eps.resize(n);
    p.h = Array::Constant(n, h);
    p.P = Array::Zero(n);
    p.c_s = Array::Zero(n);
    p.a = Array::Zero(n);
    p.deps = Array::Zero(n);
    p.Omega = Array::Ones(n);
    p.alpha = Array::Zero(n);
    p.div_v = Array::Zero(n);
    for (Index i = 0; i < n; ++i) {
        const GasState& s = tube.state_at(p.x[i]);
        p.rho[i] = s.rho;          // (1)
        p.eps[i] = s.eps;          // (2)
        p.v[i] = s.v;
        p.m[i] = s.rho * dx;       // (3)
    }
    p.first = layer;
    p.last = layer + N;
    return p;
}

}  // namespace sph
