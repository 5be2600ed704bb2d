#include "sph/finite_volume.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <string>

#include "sph/godunov.hpp"
#include "sph/vector_loops.hpp"

namespace sph {
namespace {

ConservedFlux flux_of(double gamma, const Primitive& q) {
    const double E = q.p / (gamma - 1.0) + 0.5 * q.rho * q.u * q.u;
    return {q.rho * q.u, q.rho * q.u * q.u + q.p, (E + q.p) * q.u};
}

// The cells beyond each end (two: the last real cell's slope needs one,
// the face beyond it another).
constexpr int ends = 2;

// HLLC's flux as face_flux gives it, each of its four cases computed and the
// one that applies selected, so that a loop over faces vectorises.
inline ConservedFlux hllc_flux_select(double gamma, const Primitive& L, const Primitive& R) {
    const HllcWaves w = hllc_waves(gamma, L, R);
    const ConservedFlux F_L = flux_of(gamma, L), F_R = flux_of(gamma, R);
    const auto star = [&](const Primitive& K, const ConservedFlux& F, double S_K) {
        const double E_K = K.p / (gamma - 1.0) + 0.5 * K.rho * K.u * K.u;
        const double factor = K.rho * (S_K - K.u) / (S_K - w.S_star);
        const double E_star = factor * (E_K / K.rho + (w.S_star - K.u) * (w.S_star + K.p / (K.rho * (S_K - K.u))));
        return ConservedFlux{F.mass + S_K * (factor - K.rho), F.momentum + S_K * (factor * w.S_star - K.rho * K.u),
                             F.energy + S_K * (E_star - E_K)};
    };
    const ConservedFlux S_L = star(L, F_L, w.S_L), S_R = star(R, F_R, w.S_R);
    const bool all_left = 0.0 <= w.S_L, all_right = w.S_R <= 0.0, left = 0.0 <= w.S_star;
    const auto pick = [&](double l, double r, double sl, double sr) {
        return all_left ? l : all_right ? r : left ? sl : sr;
    };
    return {pick(F_L.mass, F_R.mass, S_L.mass, S_R.mass), pick(F_L.momentum, F_R.momentum, S_L.momentum, S_R.momentum),
            pick(F_L.energy, F_R.energy, S_L.energy, S_R.energy)};
}

// Each cell's MC-limited differences of rho, u, p (cells 1 ... n - 2).
void limited_differences(In rho, In u, In p, Out s_rho, Out s_u, Out s_p, int n) {
    for (int i = 1; i + 1 < n; ++i) {
        s_rho[i] = minmod_select(minmod_select(2.0 * (rho[i] - rho[i - 1]), 2.0 * (rho[i + 1] - rho[i])), 0.5 * (rho[i + 1] - rho[i - 1]));
        s_u[i] = minmod_select(minmod_select(2.0 * (u[i] - u[i - 1]), 2.0 * (u[i + 1] - u[i])), 0.5 * (u[i + 1] - u[i - 1]));
        s_p[i] = minmod_select(minmod_select(2.0 * (p[i] - p[i - 1]), 2.0 * (p[i + 1] - p[i])), 0.5 * (p[i + 1] - p[i - 1]));
    }
}

// Each cell's two edge states half a step on (the primitive Euler
// equations, W_t + A(W) W_x = 0, with W_x the slope), where they are a gas,
// else the cell's own state. half = dt / (2 dx).
void edge_states(In rho, In u, In p, In s_rho, In s_u, In s_p, Out l_rho, Out l_u, Out l_p, Out r_rho, Out r_u, Out r_p,
                 double gamma, double half, int n) {
    for (int i = 0; i < n; ++i) {
        const double drho = -half * (u[i] * s_rho[i] + rho[i] * s_u[i]);
        const double du = -half * (u[i] * s_u[i] + s_p[i] / rho[i]);
        const double dp = -half * (u[i] * s_p[i] + gamma * p[i] * s_u[i]);
        const double lr = rho[i] + drho - 0.5 * s_rho[i], lu = u[i] + du - 0.5 * s_u[i], lp = p[i] + dp - 0.5 * s_p[i];
        const double rr = rho[i] + drho + 0.5 * s_rho[i], ru = u[i] + du + 0.5 * s_u[i], rp = p[i] + dp + 0.5 * s_p[i];
        const bool l_ok = std::min(lr, lp) > 0.0, r_ok = std::min(rr, rp) > 0.0;
        l_rho[i] = l_ok ? lr : rho[i];
        l_u[i] = l_ok ? lu : u[i];
        l_p[i] = l_ok ? lp : p[i];
        r_rho[i] = r_ok ? rr : rho[i];
        r_u[i] = r_ok ? ru : u[i];
        r_p[i] = r_ok ? rp : p[i];
    }
}

// HLLC's fluxes at the faces k = 1 ... n - 1, between cell k - 1's right edge and cell k's left.
[[gnu::flatten]] void hllc_fluxes(In r_rho, In r_u, In r_p, In l_rho, In l_u, In l_p, Out F_mass, Out F_mom, Out F_E,
                                  double gamma, int n) {
    for (int k = 1; k < n; ++k) {
        const ConservedFlux F = hllc_flux_select(gamma, {r_rho[k - 1], r_u[k - 1], r_p[k - 1]}, {l_rho[k], l_u[k], l_p[k]});
        F_mass[k] = F.mass;
        F_mom[k] = F.momentum;
        F_E[k] = F.energy;
    }
}

// Godunov's update of the conserved state of cells first ... last - 1 by
// the fluxes at their faces (ratio = dt / dx), and the primitive state.
void conserved_update(In F_mass, In F_mom, In F_E, Out mass, Out momentum, Out energy, Out rho, Out u, Out p,
                      double gamma, double ratio, int first, int last) {
    for (int i = first; i < last; ++i) {
        mass[i] -= ratio * (F_mass[i + 1] - F_mass[i]);
        momentum[i] -= ratio * (F_mom[i + 1] - F_mom[i]);
        energy[i] -= ratio * (F_E[i + 1] - F_E[i]);
        rho[i] = mass[i];
        u[i] = momentum[i] / mass[i];
        p[i] = (gamma - 1.0) * (energy[i] - 0.5 * momentum[i] * u[i]);
    }
}

// The fastest signal, max |u| + c, over cells first ... last - 1 (a
// maximum, in any order).
double fastest_signal(In rho, In u, In p, double gamma, int first, int last) {
    double speed = 0.0;
    for (int i = first; i < last; ++i) speed = std::max(speed, std::abs(u[i]) + std::sqrt(gamma * p[i] / rho[i]));
    return speed;
}

}  // namespace

ConservedFlux face_flux(RiemannSolver solver, double gamma, const Primitive& L, const Primitive& R) {
    if (solver != RiemannSolver::hllc) {   // the state at the face, x/t = 0, of the exact solution
        const ExactSample s = ExactRiemann(gamma, L, R).sample(0.0, 1.0);
        return flux_of(gamma, {s.rho, s.u, s.p});
    }
    const HllcWaves w = hllc_waves(gamma, L, R);
    if (0.0 <= w.S_L) return flux_of(gamma, L);
    if (w.S_R <= 0.0) return flux_of(gamma, R);
    // The star state on the side of the face (Toro 10.39), and F* = F_K + S_K (U*_K - U_K) (Toro 10.38).
    const bool left = 0.0 <= w.S_star;
    const Primitive& K = left ? L : R;
    const double S_K = left ? w.S_L : w.S_R;
    const double E_K = K.p / (gamma - 1.0) + 0.5 * K.rho * K.u * K.u;
    const double factor = K.rho * (S_K - K.u) / (S_K - w.S_star);
    const double U_star[3] = {factor, factor * w.S_star,
                              factor * (E_K / K.rho + (w.S_star - K.u) * (w.S_star + K.p / (K.rho * (S_K - K.u))))};
    const double U_K[3] = {K.rho, K.rho * K.u, E_K};
    const ConservedFlux F = flux_of(gamma, K);
    return {F.mass + S_K * (U_star[0] - U_K[0]), F.momentum + S_K * (U_star[1] - U_K[1]),
            F.energy + S_K * (U_star[2] - U_K[2])};
}

Run run_finite_volume(const std::vector<Region>& regions, int N, double gamma, double cfl,
                      const std::vector<double>& outputs, RiemannSolver solver) {
    const double x_lo = regions.front().x_lo, x_hi = regions.back().x_hi, dx = (x_hi - x_lo) / N;
    const int n = N + 2 * ends;
    // The conserved state of every cell, and the primitive one worked out from it.
    std::vector<double> mass(n), momentum(n), energy(n), rho(n), u(n), p(n);
    std::vector<double> s_rho(n), s_u(n), s_p(n);   // limited differences across a cell
    std::vector<double> F_mass(n), F_mom(n), F_E(n);   // face k between cells k - 1 and k
    struct Edges { std::vector<double> rho, u, p; };
    Edges left_edge{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n)}, right_edge = left_edge;
    for (int i = 0; i < n; ++i) {
        const double x = x_lo + (std::clamp(i - ends, 0, N - 1) + 0.5) * dx;
        std::size_t r = 0;
        while (r + 1 < regions.size() && x > regions[r].x_hi) ++r;
        const GasState& g = regions[r].state;
        rho[i] = g.rho;
        u[i] = g.v;
        p[i] = (gamma - 1.0) * g.rho * g.eps;
        mass[i] = g.rho;
        momentum[i] = g.rho * g.v;
        energy[i] = g.rho * (g.eps + 0.5 * g.v * g.v);
    }
    Run run;
    double t = 0.0;
    long steps = 0;
    const auto started = std::chrono::steady_clock::now();
    const auto gas = [&](int i) { return rho[i] > 0.0 && p[i] > 0.0 && std::isfinite(rho[i] + u[i] + p[i]); };
    for (const double t_out : outputs) {
        while (t < t_out && !run.stopped) {
            const double dt_step = cfl * dx / fastest_signal(rho.data(), u.data(), p.data(), gamma, ends, n - ends);
            if (!(dt_step > 0.0) || !std::isfinite(dt_step)) {
                run.stopped = "finite volumes: the time step collapsed at t = " + std::to_string(t);
                break;
            }
            const bool lands = t + dt_step >= t_out;
            const double dt = lands ? t_out - t : dt_step, half = 0.5 * dt / dx;
            // MC-limited differences across each cell (zero in the outermost),
            // each cell's edges half a step on, and the fluxes between them.
            limited_differences(rho.data(), u.data(), p.data(), s_rho.data(), s_u.data(), s_p.data(), n);
            s_rho[0] = s_u[0] = s_p[0] = s_rho[n - 1] = s_u[n - 1] = s_p[n - 1] = 0.0;
            edge_states(rho.data(), u.data(), p.data(), s_rho.data(), s_u.data(), s_p.data(), left_edge.rho.data(),
                        left_edge.u.data(), left_edge.p.data(), right_edge.rho.data(), right_edge.u.data(),
                        right_edge.p.data(), gamma, half, n);
            if (solver == RiemannSolver::hllc) {   // a vector of faces at a time
                hllc_fluxes(right_edge.rho.data(), right_edge.u.data(), right_edge.p.data(), left_edge.rho.data(),
                            left_edge.u.data(), left_edge.p.data(), F_mass.data(), F_mom.data(), F_E.data(), gamma, n);
            } else {   // the exact solver, one face at a time
                for (int k = 1; k < n; ++k) {
                    const ConservedFlux F = face_flux(solver, gamma, {right_edge.rho[k - 1], right_edge.u[k - 1], right_edge.p[k - 1]},
                                                      {left_edge.rho[k], left_edge.u[k], left_edge.p[k]});
                    F_mass[k] = F.mass;
                    F_mom[k] = F.momentum;
                    F_E[k] = F.energy;
                }
            }
            conserved_update(F_mass.data(), F_mom.data(), F_E.data(), mass.data(), momentum.data(), energy.data(), rho.data(),
                             u.data(), p.data(), gamma, dt / dx, ends, n - ends);
            for (int k = 0; k < ends; ++k) {   // transmissive ends
                rho[k] = rho[ends];
                u[k] = u[ends];
                p[k] = p[ends];
                rho[n - 1 - k] = rho[n - 1 - ends];
                u[n - 1 - k] = u[n - 1 - ends];
                p[n - 1 - k] = p[n - 1 - ends];
            }
            t = lands ? t_out : t + dt;
            ++steps;
            for (int i = ends; i < n - ends; ++i)
                if (!gas(i)) {
                    run.stopped = "finite volumes: cell " + std::to_string(i - ends) + " is not a gas at t = " + std::to_string(t);
                    break;
                }
        }
        if (run.stopped) break;
    }
    run.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    run.t = t;
    run.steps = steps;
    Particles& c = run.p;
    for (Array* a : c.arrays()) a->setZero(N);
    c.Omega.setOnes();
    for (int j = 0; j < N; ++j) {
        const int i = j + ends;
        c.x[j] = x_lo + (j + 0.5) * dx;
        c.m[j] = rho[i] * dx;
        c.rho[j] = rho[i];
        c.v[j] = u[i];
        c.P[j] = p[i];
        c.eps[j] = p[i] / ((gamma - 1.0) * rho[i]);
        c.c_s[j] = std::sqrt(gamma * p[i] / rho[i]);
        c.h[j] = dx;
    }
    c.first = 0;
    c.last = N;
    c.x_lo = x_lo;
    c.x_hi = x_hi;
    run.v = c.v;
    return run;
}

}  // namespace sph
