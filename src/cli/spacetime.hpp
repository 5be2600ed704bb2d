// The space-time image of `sph run --out`, recorded while the run goes so
// that no step's particles need be kept.
#pragma once

#include <algorithm>
#include <cmath>

#include "plot/figure.hpp"
#include "scene/scene.hpp"
#include "sph/particles.hpp"

namespace sph_cli {

// Density on a grid of x and t for the space-time figure: each row is the
// particles' density interpolated linearly to the grid, recorded as soon as
// the run passes the row's time.
class SpaceTime {
public:
    SpaceTime(const sph::Scene& sc) : sc_(sc) { h_.nx = 480; h_.ny = 360; }
    void record(const sph::Particles& p, double t) {
        while (rows_ < h_.ny && t >= sc_.t_end * rows_ / (h_.ny - 1) - 1e-15) {
            for (int c = 0; c < h_.nx; ++c) {
                const double x = sc_.x_min + (c + 0.5) * (sc_.x_max - sc_.x_min) / h_.nx;
                h_.values.push_back(density_at(p, x));
            }
            ++rows_;
        }
    }
    plot::Heatmap finish() {
        // Strong contrasts read better on a log scale.
        double lo = 1e300, hi = 0;
        for (double v : h_.values) if (v > 0) { lo = std::min(lo, v); hi = std::max(hi, v); }
        const bool log = hi > 20 * lo;
        if (log) for (double& v : h_.values) v = v > 0 ? std::log10(v) : NAN;
        h_.label = log ? "log₁₀ ρ" : "ρ";
        while (rows_ < h_.ny) { h_.values.insert(h_.values.end(), h_.nx, NAN); ++rows_; }   // a run cut short
        h_.x_min = sc_.x_min; h_.x_max = sc_.x_max; h_.y_min = 0; h_.y_max = sc_.t_end;
        return h_;
    }

private:
    static double density_at(const sph::Particles& p, double x) {
        const double* b = p.x.data() + p.first;
        const double* e = p.x.data() + p.last;
        const double* it = std::lower_bound(b, e, x);
        // Beyond the end particles: their value within one smoothing length
        // (the gas reaches the wall), no gas farther out.
        if (it == b) return x > p.x[p.first] - p.h[p.first] ? p.rho[p.first] : NAN;
        if (it == e) return x < p.x[p.last - 1] + p.h[p.last - 1] ? p.rho[p.last - 1] : NAN;
        const sph::Index j = p.first + (it - b);
        const double f = (x - p.x[j - 1]) / (p.x[j] - p.x[j - 1]);
        return p.rho[j - 1] + f * (p.rho[j] - p.rho[j - 1]);
    }
    const sph::Scene& sc_;
    plot::Heatmap h_;
    int rows_ = 0;
};

}  // namespace sph_cli
