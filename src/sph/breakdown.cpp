#include "sph/breakdown.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "sph/parallel.hpp"

namespace sph {

namespace {

// What broke and where, in the words each kind has always used.
std::string what_broke(const Breakdown& b) {
    using Kind = Breakdown::Kind;
    char why[200];
    switch (b.kind) {
        case Kind::not_finite:
            std::snprintf(why, sizeof why, "particle %ld: %s = %g is not finite", b.particle, b.quantity, b.value);
            return why;
        case Kind::density_not_positive:
            std::snprintf(why, sizeof why, "particle %ld: rho = %g <= 0", b.particle, b.value);
            return why;
        case Kind::energy_negative:
            std::snprintf(why, sizeof why, "particle %ld at x = %.4f: eps = %.3g < 0 (more heat taken than there was)",
                          b.particle, b.x, b.value);
            return why;
        case Kind::crossed:
            std::snprintf(why, sizeof why, "particles %ld and %ld at x = %.4f crossed (interpenetration)", b.particle - 1,
                          b.particle, b.x);
            return why;
        case Kind::out_of_order:
            return "particles out of order: x[" + std::to_string(b.particle) + "] = " + std::to_string(b.x) + " < x[" +
                   std::to_string(b.particle - 1) + "] = " + std::to_string(b.x_before);
        case Kind::no_smoothing_length:
            return "particle " + std::to_string(b.particle) + ": no smoothing length satisfies h = eta m / rho";
        case Kind::failed:
            return b.detail;
        case Kind::step_limit: {
            char s[160];
            std::snprintf(s, sizeof s, "stopped at t = %.6g after %ld steps (the step limit)", b.t, b.step);
            return s;
        }
        case Kind::step_collapsed: {
            char s[160];
            std::snprintf(s, sizeof s, "at t = %.6g the time step fell to %.3g, below its floor %.3g", b.t, b.dt,
                          b.dt_min);
            return s;
        }
    }
    return b.detail;
}

}  // namespace

std::string Breakdown::message() const {
    switch (when) {
        case When::now: break;
        case When::start: return "at t = 0: " + what_broke(*this);
        case When::step: {
            char s[64];
            std::snprintf(s, sizeof s, "broke down in step %ld, at t = %.6g: ", step, t);
            return s + what_broke(*this);
        }
        case When::step_gone_back: {
            char s[160];
            std::snprintf(s, sizeof s, "broke down in step %ld, at t = %.6g (last good state: t = %.6g): ", step, t,
                          t_good);
            return s + what_broke(*this);
        }
    }
    return what_broke(*this);
}

std::optional<Breakdown> breakdown(const Particles& p, int threads) {
    // Almost always all is well: one branch-free count of the particles that
    // fail a test says so (it vectorises), and only a failure pays for the
    // search below that names the particle. A comparison with NaN is false,
    // and |value| <= max is false for an infinity: the tests fail for values
    // that are not finite.
    {
        constexpr double max = std::numeric_limits<double>::max();
        const double *x = p.x.data(), *v = p.v.data(), *eps = p.eps.data(), *rho = p.rho.data(), *P = p.P.data();
        Index failures = 0;
        for_each_piece(0, p.size(), threads, [&](Index b, Index e) {
            Index mine = 0;
            for (Index i = std::max(b, p.first); i < std::min(e, p.last); ++i)
                mine += !((std::abs(x[i]) <= max) & (std::abs(v[i]) <= max) & (std::abs(P[i]) <= max) &
                          (eps[i] >= 0.0) & (eps[i] <= max) & (rho[i] > 0.0) & (rho[i] <= max));
            for (Index i = std::max(b, Index(1)); i < e; ++i) mine += !(x[i] > x[i - 1]);
#pragma omp atomic
            failures += mine;
        });
        if (failures == 0) return std::nullopt;
    }
    using Kind = Breakdown::Kind;
    for (Index i = p.first; i < p.last; ++i) {
        const long particle = long(i - p.first);
        const double values[] = {p.x[i], p.v[i], p.eps[i], p.rho[i], p.P[i]};
        const char* names[] = {"x", "v", "eps", "rho", "P"};
        for (int k = 0; k < 5; ++k)
            if (!std::isfinite(values[k]))
                return Breakdown{.kind = Kind::not_finite, .particle = particle, .x = p.x[i], .quantity = names[k],
                                 .value = values[k]};
        if (!(p.rho[i] > 0.0))
            return Breakdown{.kind = Kind::density_not_positive, .particle = particle, .x = p.x[i], .value = p.rho[i]};
        if (p.eps[i] < 0.0)
            return Breakdown{.kind = Kind::energy_negative, .particle = particle, .x = p.x[i], .value = p.eps[i]};
    }
    for (Index i = 1; i < p.size(); ++i)
        if (!(p.x[i] > p.x[i - 1]))
            return Breakdown{.kind = Kind::crossed, .particle = long(i - p.first), .x = p.x[i], .x_before = p.x[i - 1]};
    return std::nullopt;
}

}  // namespace sph
