#include "scene/measures.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include "scene/scene_run.hpp"
#include "sph/conserved.hpp"

namespace sph {
namespace {

double spacing(const Particles& p, Index i) { return p.m[i] / p.rho[i]; }

// The L1 error over [lo, hi], over the volume-weighted mean exact density.
double normalised_L1(const Run& run, const ExactRiemann& exact, double lo, double hi) {
    const Particles& p = run.p;
    double error = 0, mass_exact = 0, volume = 0;
    long n = 0;
    for (Index i = p.first; i < p.last; ++i) {
        if (p.x[i] < lo || p.x[i] > hi) continue;
        const double rho_exact = exact.sample(p.x[i], run.t).rho;
        error += std::abs(p.rho[i] - rho_exact);
        mass_exact += rho_exact * spacing(p, i);
        volume += spacing(p, i);
        ++n;
    }
    return n ? (error / n) / (mass_exact / volume) : NAN;
}

struct Shock {
    double x_exact;      // where it is at time t
    double rho_ahead, rho_behind;
    bool moves_right;
};

// The exact shocks at time t (a side's wave is a shock where p* exceeds
// that side's pressure).
std::vector<Shock> shocks(const ExactRiemann& e, double t) {
    const auto w = e.waves();
    std::vector<Shock> out;
    const double tiny = 1e-12 * t;
    const auto left = e.sample(e.x0() + (w.left_head - 1.0) * t - tiny, t);   // the undisturbed left state
    const auto right = e.sample(e.x0() + (w.right_head + 1.0) * t + tiny, t);
    if (e.p_star() > left.p) out.push_back({e.x0() + w.left_head * t, left.rho, e.rho_star_left(), false});
    if (e.p_star() > right.p) out.push_back({e.x0() + w.right_head * t, right.rho, e.rho_star_right(), true});
    return out;
}

}  // namespace

double energy_error(double E_start, const Run& run) { return total_energy(run.p, run.v) / E_start - 1.0; }

double smallest_gap(const Run& run) {
    const Particles& p = run.p;
    double gap = INFINITY;
    for (Index i = p.first; i + 1 < p.last; ++i)
        gap = std::min(gap, (p.x[i + 1] - p.x[i]) / std::min(spacing(p, i), spacing(p, i + 1)));
    return gap;
}

Measures measure(const Scene& sc, const Run& run, const ExactRiemann& exact) {
    const Particles& p = run.p;
    const double t = run.t;
    Measures m;
    const auto [lo, hi] = error_window(sc, t);
    m.L1_window = normalised_L1(run, exact, lo, hi);
    m.L1_tube = normalised_L1(run, exact, -INFINITY, INFINITY);
    m.min_gap = smallest_gap(run);

    // The contact: its blip and its heat.
    const double contact = exact.x0() + exact.waves().contact * t;
    const double eps_L = exact.p_star() / ((sc.model.gamma - 1.0) * exact.rho_star_left());
    const double eps_R = exact.p_star() / ((sc.model.gamma - 1.0) * exact.rho_star_right());
    const bool has_contact = std::abs(exact.rho_star_left() - exact.rho_star_right()) >
                             1e-6 * std::max(exact.rho_star_left(), exact.rho_star_right());
    m.blip = has_contact ? 0.0 : NAN;
    Index nearest = p.first;
    for (Index i = p.first; i < p.last; ++i) {
        if (std::abs(p.x[i] - contact) < std::abs(p.x[nearest] - contact)) nearest = i;
        if (has_contact && std::abs(p.x[i] - contact) < 6 * spacing(p, i))
            m.blip = std::max(m.blip, std::abs(p.P[i] / exact.p_star() - 1.0));
    }
    m.eps_overshoot = std::abs(eps_L / eps_R - 1.0) < 0.01 ? p.eps[nearest] / std::max(eps_L, eps_R) - 1.0 : NAN;

    // The shocks: position and the gas behind.
    m.shock_error = m.eps_post_shock = NAN;
    for (const Shock& s : shocks(exact, t)) {
        const double half = 0.5 * (s.rho_ahead + s.rho_behind);
        double x_num = NAN;
        if (s.moves_right) {
            for (Index i = p.last - 1; i > p.first; --i)
                if (p.rho[i - 1] > half && p.rho[i] <= half) {   // rho falls through half from i-1 to i
                    x_num = p.x[i - 1] + (half - p.rho[i - 1]) / (p.rho[i] - p.rho[i - 1]) * (p.x[i] - p.x[i - 1]);
                    break;
                }
        } else {
            for (Index i = p.first; i + 1 < p.last; ++i)
                if (p.rho[i + 1] > half && p.rho[i] <= half) {
                    x_num = p.x[i] + (half - p.rho[i]) / (p.rho[i + 1] - p.rho[i]) * (p.x[i + 1] - p.x[i]);
                    break;
                }
        }
        const double error = (x_num - s.x_exact) / std::abs(s.x_exact - exact.x0());
        const double a = contact + 0.25 * (s.x_exact - contact), b = contact + 0.75 * (s.x_exact - contact);
        std::vector<double> ratios;
        for (Index i = p.first; i < p.last; ++i)
            if (p.x[i] >= std::min(a, b) && p.x[i] <= std::max(a, b))
                ratios.push_back(p.eps[i] / exact.sample(p.x[i], t).eps - 1.0);
        double median = NAN;
        if (!ratios.empty()) {
            std::nth_element(ratios.begin(), ratios.begin() + long(ratios.size() / 2), ratios.end());
            median = ratios[ratios.size() / 2];
        }
        if (!(std::abs(error) <= std::abs(m.shock_error))) m.shock_error = error;   // NaN so far: take it
        if (!(std::abs(median) <= std::abs(m.eps_post_shock))) m.eps_post_shock = median;
    }
    return m;
}

}  // namespace sph
