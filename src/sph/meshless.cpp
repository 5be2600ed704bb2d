#include "sph/meshless.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "sph/eos.hpp"
#include "sph/ghosts.hpp"
#include "sph/kernels.hpp"
#include "sph/stepping.hpp"
#include "sph/vector_loops.hpp"

namespace sph {
namespace {

// The MC limiter with selections in place of minmod's branches (the same
// values), for loops that vectorise.
inline double mc_select(double l, double r) {
    return minmod_select(minmod_select(2.0 * l, 2.0 * r), 0.5 * (l + r));
}

// ---------------------------------------------------------------------------
// The nearest form, face by face: the solver's loops. They compute what
// lessons/12_meshless/meshless.cpp computes, in loops over whole arrays
// (the slopes, the faces, the cells) without branches, which the compiler
// vectorises; HLLC's faces a vector at a time (hllc_star is written with
// selections), the other solvers' one by one.

// (12.2): MC on the one-sided differences between neighbouring particles;
// the first and last particle, which have one neighbour, 0.
void nearest_slopes(In x, In rho, In v, In P, Out s_rho, Out s_v, Out s_P, Index n) {
    for (Index i = 1; i + 1 < n; ++i) {
        const double to_l = 1.0 / (x[i] - x[i - 1]), to_r = 1.0 / (x[i + 1] - x[i]);
        s_rho[i] = mc_select((rho[i] - rho[i - 1]) * to_l, (rho[i + 1] - rho[i]) * to_r);
        s_v[i] = mc_select((v[i] - v[i - 1]) * to_l, (v[i + 1] - v[i]) * to_r);
        s_P[i] = mc_select((P[i] - P[i - 1]) * to_l, (P[i + 1] - P[i]) * to_r);
    }
    s_rho[0] = s_v[0] = s_P[0] = 0.0;
    s_rho[n - 1] = s_v[n - 1] = s_P[n - 1] = 0.0;
}

// (12.4) at the faces k = (k, k + 1): each side's half-step state carried
// to its cell's edge, V/2 from its centre, and the face's Riemann problem.
template <bool hllc>
[[gnu::flatten]] void nearest_faces(In m, In rho, In qrho, In qv, In qP, In s_rho, In s_v, In s_P, Out P_star, Out u_star,
                                    RiemannSolver solver, double gamma, Index faces) {
    for (Index k = 0; k < faces; ++k) {
        const Index l = k, r = k + 1;
        const double half_l = 0.5 * m[l] / rho[l], half_r = 0.5 * m[r] / rho[r];
        // Each side's state at its edge, or where that is not a gas its own.
        const double rho_l = qrho[l] + s_rho[l] * half_l, P_l = qP[l] + s_P[l] * half_l;
        const double rho_r = qrho[r] - s_rho[r] * half_r, P_r = qP[r] - s_P[r] * half_r;
        const bool gas_l = is_gas(rho_l, P_l), gas_r = is_gas(rho_r, P_r);
        const Primitive L{gas_l ? rho_l : qrho[l], gas_l ? qv[l] + s_v[l] * half_l : qv[l], gas_l ? P_l : qP[l]};
        const Primitive R{gas_r ? rho_r : qrho[r], gas_r ? qv[r] - s_v[r] * half_r : qv[r], gas_r ? P_r : qP[r]};
        Star star;
        if constexpr (hllc) star = hllc_star(gamma, L, R);
        else star = star_state(solver, gamma, L, R);
        P_star[k] = star.p;
        u_star[k] = star.u;
    }
}

// (12.5), (12.6): what a real cell's two faces do to it.
void nearest_rates(In P_star, In u_star, Out dmom, Out dE, Out dV, Out u, Index first, Index last) {
    for (Index i = first; i < last; ++i) {
        const Index left = i - 1, right = i;   // the faces (i - 1, i) and (i, i + 1)
        dmom[i] = -(P_star[right] - P_star[left]);
        dE[i] = -(P_star[right] * u_star[right] - P_star[left] * u_star[left]);
        dV[i] = u_star[right] - u_star[left];
        u[i] = 0.5 * (u_star[left] + u_star[right]);
    }
}

// ---------------------------------------------------------------------------
// The kernel form, range by range over the neighbour search's band (pairs
// (i, i + k), sph/neighbours.hpp): the same sums as the lesson's pair by
// pair, each particle's terms added in another order. Pairs in the band
// that do not interact have W = 0 on both sides and add zero.

template <class K>
void kernel_volumes_of(const Particles& p, Pairs& pairs, KernelGeometry& g) {
    const Index n = p.size();
    Array& omega = g.omega;
    Array& moment = g.E_inv;   // sum_j (x_j - x_i)^2 W_ij(h_i) first, then 1/E_i
    omega.resize(n);
    moment.setZero(n);
    In x = p.x.data(), h = p.h.data();
    for (Index i = 0; i < n; ++i) omega[i] = K::W(0.0, 1.0 / h[i]);   // the particle's own share
    for (const auto& r : pairs.ranges)
        for (Index i = r.begin; i < r.end; ++i) {
            const Index j = i + r.k;
            const double x_ij = x[i] - x[j];
            const double W_i = K::W(x_ij, 1.0 / h[i]), W_j = K::W(x_ij, 1.0 / h[j]);
            omega[i] += W_i;                   // (12.8)
            omega[j] += W_j;
            moment[i] += x_ij * x_ij * W_i;    // (12.9): E_i omega_i
            moment[j] += x_ij * x_ij * W_j;
        }
    for (Index i = 0; i < n; ++i) moment[i] = moment[i] > 0.0 ? omega[i] / moment[i] : 0.0;   // 1/E_i
}

template <class K>
void kernel_gradients_of(const Particles& p, Pairs& pairs, const KernelGeometry& g, CellSlopes& s) {
    const Index n = p.size();
    In x = p.x.data(), h = p.h.data();
    const Array* q[3] = {&p.rho, &p.v, &p.P};
    Array* out[3] = {&s.rho, &s.v, &s.P};
    // Per quantity: the sum (slope_sums 0-2), the least q seen (3-5) and
    // the largest (slopes 0-2); and half the farthest neighbour's distance.
    auto& sum_least = pairs.scratch.slope_sums;
    auto& largest = pairs.scratch.slopes;
    Array& reach = pairs.scratch.pair_W;
    reach.setZero(n);
    for (int c = 0; c < 3; ++c) {
        sum_least[c].setZero(n);
        sum_least[3 + c] = *q[c];
        largest[c] = *q[c];
    }
    for (const auto& r : pairs.ranges)
        for (Index i = r.begin; i < r.end; ++i) {
            const Index j = i + r.k;
            const double x_ij = x[i] - x[j];
            const double W_i = K::W(x_ij, 1.0 / h[i]), W_j = K::W(x_ij, 1.0 / h[j]);
            // Who sees whom: a weight not too small against one's own.
            const bool i_sees_j = W_i >= seen_weight * K::W(0.0, 1.0 / h[i]);
            const bool j_sees_i = W_j >= seen_weight * K::W(0.0, 1.0 / h[j]);
            for (int c = 0; c < 3; ++c) {
                const double dq = (*q[c])[j] - (*q[c])[i];
                sum_least[c][i] -= dq * x_ij * W_i;   // (q_j - q_i)(x_j - x_i) W_ij(h_i)
                sum_least[c][j] -= dq * x_ij * W_j;   // (q_i - q_j)(x_i - x_j) W_ij(h_j), the same product
                if (i_sees_j) {
                    sum_least[3 + c][i] = std::min(sum_least[3 + c][i], (*q[c])[j]);
                    largest[c][i] = std::max(largest[c][i], (*q[c])[j]);
                }
                if (j_sees_i) {
                    sum_least[3 + c][j] = std::min(sum_least[3 + c][j], (*q[c])[i]);
                    largest[c][j] = std::max(largest[c][j], (*q[c])[i]);
                }
            }
            if (i_sees_j) reach[i] = std::max(reach[i], 0.5 * std::abs(x_ij));
            if (j_sees_i) reach[j] = std::max(reach[j], 0.5 * std::abs(x_ij));
        }
    for (int c = 0; c < 3; ++c) {
        out[c]->resize(n);
        for (Index i = 0; i < n; ++i) {
            const double g_i = g.E_inv[i] * sum_least[c][i] / g.omega[i];   // (12.9)
            (*out[c])[i] = bj_limited(g_i, (*q[c])[i], sum_least[3 + c][i], largest[c][i], reach[i]);
        }
    }
}

// (12.10), (12.11): each pair's face and its Riemann problem.
template <class K>
void kernel_fluxes_of(const Particles& p, const Model& model, Pairs& pairs, const MeshlessWork& w, FaceRates& f) {
    In x = p.x.data(), h = p.h.data(), omega = w.g.omega.data(), E_inv = w.g.E_inv.data();
    const CellSlopes& s = w.s;
    const HalfStep& q = w.q;
    Out dmom = f.dmom.data(), dE = f.dE.data();
    for (const auto& r : pairs.ranges)
        for (Index i = r.begin; i < r.end; ++i) {
            const Index j = i + r.k;
            const double x_ij = x[i] - x[j];
            const double W_i = K::W(x_ij, 1.0 / h[i]), W_j = K::W(x_ij, 1.0 / h[j]);
            if (W_i == 0.0 && W_j == 0.0) continue;
            // V_i psi_j(x_i) = W_ij(h_i) / omega_i^2
            const double A_ij = -x_ij * (W_i * E_inv[i] / (omega[i] * omega[i]) + W_j * E_inv[j] / (omega[j] * omega[j]));
            const Side left{x[i], q.rho[i], q.v[i], q.P[i], s.rho[i], s.v[i], s.P[i]};
            const Side right{x[j], q.rho[j], q.v[j], q.P[j], s.rho[j], s.v[j], s.P[j]};
            const Star star = pair_star(model.godunov, model.gamma, left, right);
            dmom[i] -= star.p * A_ij;            // (12.11)
            dmom[j] += star.p * A_ij;
            dE[i] -= star.p * star.u * A_ij;
            dE[j] += star.p * star.u * A_ij;
        }
}

// (12.3), every particle.
void half_step_loop(In rho, In v, In P, In s_v, In s_P, Out q_rho, Out q_v, Out q_P, double half, double gamma, Index n) {
    for (Index i = 0; i < n; ++i) {
        const double r = rho[i] - half * rho[i] * s_v[i];   // (12.3)
        const double u = v[i] - half * s_P[i] / rho[i];
        const double pr = P[i] - half * gamma * P[i] * s_v[i];
        const bool gas = is_gas(r, pr);
        q_rho[i] = gas ? r : rho[i];
        q_v[i] = gas ? u : v[i];
        q_P[i] = gas ? pr : P[i];
    }
}

// (12.5), (12.6), the real particles: the kernel form's move with the gas,
// the nearest form's cells with their faces.
template <bool kernel>
void update_loop(In m, In dmom, In dE, In dV, In u, Out v, Out eps, Out x, Out rho, double dt, Index first, Index last) {
    for (Index i = first; i < last; ++i) {
        const double v_new = v[i] + dt * dmom[i] / m[i];           // (12.5)
        const double v_bar = 0.5 * (v[i] + v_new);
        eps[i] += dt * (dE[i] - v_bar * dmom[i]) / m[i];           // (12.5), E_i less the kinetic
        v[i] = v_new;
        if constexpr (kernel) {
            x[i] += dt * v_bar;   // with the gas; its volume from (12.8) there
        } else {
            x[i] += dt * u[i];                                     // (12.6)
            rho[i] = m[i] / (m[i] / rho[i] + dt * dV[i]);          // (12.6), (12.1)
        }
    }
}

// (12.7): the faces' waves between the cells' own states, a vector of
// faces at a time, then each real cell's step; a minimum, which does not
// depend on the order.
void face_waves(In rho, In v, In P, Out S_L, Out S_star, Out S_R, double gamma, Index faces) {
    for (Index k = 0; k < faces; ++k) {
        const HllcWaves w = hllc_waves(gamma, {rho[k], v[k], P[k]}, {rho[k + 1], v[k + 1], P[k + 1]});
        S_L[k] = w.S_L;
        S_star[k] = w.S_star;
        S_R[k] = w.S_R;
    }
}
double time_step_loop(In m, In rho, In c_s, In v, In S_L, In S_star, In S_R, double cfl, Index first, Index last) {
    double dt = std::numeric_limits<double>::infinity();
    for (Index i = first; i < last; ++i) {
        const HllcWaves left{S_L[i - 1], S_star[i - 1], S_R[i - 1], 0.0, false}, right{S_L[i], S_star[i], S_R[i], 0.0, false};
        dt = std::min(dt, cfl * (m[i] / rho[i]) / cell_signal_speed(v[i], c_s[i], left, right, std::max(0.0, v[i - 1] - v[i + 1])));   // (12.7)
    }
    return dt;
}

struct FastMeshless final : MeshlessSteps {
    void kernel_volumes(const Particles& p, const Model& model, Pairs& pairs, KernelGeometry& g) const override {
        with_kernel(model.kernel, [&](auto k) { kernel_volumes_of<decltype(k)>(p, pairs, g); });
    }
    void slopes(const Particles& p, const Model& model, MeshlessWork& w) const override {
        const Index n = p.size();
        if (model.godunov.order != 2) {
            w.s.rho.setZero(n);
            w.s.v.setZero(n);
            w.s.P.setZero(n);
            return;
        }
        if (model.kernel_faces()) {
            with_kernel(model.kernel, [&](auto k) { kernel_gradients_of<decltype(k)>(p, w.pairs, w.g, w.s); });
            return;
        }
        w.s.rho.resize(n);
        w.s.v.resize(n);
        w.s.P.resize(n);
        nearest_slopes(p.x.data(), p.rho.data(), p.v.data(), p.P.data(), w.s.rho.data(), w.s.v.data(), w.s.P.data(), n);
    }
    void half_step(const Particles& p, const Model& model, double dt, MeshlessWork& w) const override {
        const Index n = p.size();
        w.q.rho.resize(n);
        w.q.v.resize(n);
        w.q.P.resize(n);
        half_step_loop(p.rho.data(), p.v.data(), p.P.data(), w.s.v.data(), w.s.P.data(), w.q.rho.data(), w.q.v.data(),
                       w.q.P.data(), 0.5 * dt, model.gamma, n);
    }
    void face_fluxes(const Particles& p, const Model& model, MeshlessWork& w) const override {
        const Index n = p.size();
        FaceRates& f = w.f;
        f.dmom.setZero(n);
        f.dE.setZero(n);
        if (model.kernel_faces()) {
            with_kernel(model.kernel, [&](auto k) { kernel_fluxes_of<decltype(k)>(p, model, w.pairs, w, f); });
            return;
        }
        f.dV.setZero(n);
        f.u.setZero(n);
        w.P_star.resize(n - 1);
        w.u_star.resize(n - 1);
        const auto faces = [&](auto hllc) {
            nearest_faces<decltype(hllc)::value>(p.m.data(), p.rho.data(), w.q.rho.data(), w.q.v.data(), w.q.P.data(),
                                                 w.s.rho.data(), w.s.v.data(), w.s.P.data(), w.P_star.data(),
                                                 w.u_star.data(), model.godunov.solver, model.gamma, n - 1);
        };
        with_flag(model.godunov.solver == RiemannSolver::hllc, faces);
        nearest_rates(w.P_star.data(), w.u_star.data(), f.dmom.data(), f.dE.data(), f.dV.data(), f.u.data(), p.first,
                      p.last);
    }
    void update(Particles& p, const Model& model, double dt, const MeshlessWork& w) const override {
        with_flag(model.kernel_faces(), [&](auto kernel) {
            update_loop<decltype(kernel)::value>(p.m.data(), w.f.dmom.data(), w.f.dE.data(), w.f.dV.data(), w.f.u.data(),
                                                 p.v.data(), p.eps.data(), p.x.data(), p.rho.data(), dt, p.first, p.last);
        });
    }
    double time_step(const Particles& p, const Model& model, MeshlessWork& w) const override {
        const Index faces = p.size() - 1;
        for (Array* a : {&w.S_L, &w.S_star, &w.S_R}) a->resize(faces);
        face_waves(p.rho.data(), p.v.data(), p.P.data(), w.S_L.data(), w.S_star.data(), w.S_R.data(), model.gamma, faces);
        return time_step_loop(p.m.data(), p.rho.data(), p.c_s.data(), p.v.data(), w.S_L.data(), w.S_star.data(),
                              w.S_R.data(), model.cfl, p.first, p.last);
    }
};

// The kernel form's geometry of a fixed boundary particle, which stands for
// the undisturbed rest of a longer tube: that of an endless lattice at its
// spacing m/rho and its h.
template <class K>
void endless_lattice_geometry(double spacing, double h, double& omega, double& E_inv) {
    omega = K::W(0.0, 1.0 / h);
    double moment = 0.0;
    for (int k = 1; k * spacing < K::reach * h; ++k) {
        const double r = k * spacing, w = K::W(r, 1.0 / h);
        omega += 2.0 * w;
        moment += 2.0 * r * r * w;
    }
    E_inv = moment > 0.0 ? omega / moment : 0.0;
}

}  // namespace

const MeshlessSteps& fast_meshless_steps() {
    static const FastMeshless steps;
    return steps;
}

void slopes_at_the_ends(const Particles& p, const Model& model, CellSlopes& s) {
    if (model.boundary == Boundary::fixed) {
        for (Index i = 0; i < p.size(); ++i)
            if (!p.is_real(i)) s.rho[i] = s.v[i] = s.P[i] = 0.0;
        return;
    }
    if (!has_ghosts(model.boundary)) return;
    const double sign = model.boundary == Boundary::reflecting ? -1.0 : 1.0;
    std::size_t g = 0;
    for (Index i = 0; i < p.size(); ++i) {
        if (p.is_real(i)) continue;
        const Index from = p.ghost_source[g++];
        s.rho[i] = sign * s.rho[from];
        s.v[i] = s.v[from];
        s.P[i] = sign * s.P[from];
    }
}


void refresh_meshless(Particles& p, const Model& model, MeshlessWork& w, const MeshlessSteps& steps, double dt,
                      bool start) {
    if (!start) drift_boundary_particles(p, model, dt);
    const Index f = p.first, n = p.real_count();
    const double eta = model.h_over_dx;
    p.h.segment(f, n) = eta * p.m.segment(f, n) / p.rho.segment(f, n);
    rebuild_ghosts(p, model.boundary);
    if (p.first < 1 || p.size() - p.last < 1)   // every real cell has two faces
        throw std::runtime_error("meshless finite mass: the tube needs ends (fixed, reflecting or periodic), not none");
    if (model.kernel_faces()) {
        const int passes = start ? 3 : 1;   // h from the volume before (lagged), at the start to a fixed point
        for (int pass = 0; pass < passes; ++pass) {
            if (pass > 0) {
                p.h.segment(p.first, n) = eta * p.m.segment(p.first, n) / p.rho.segment(p.first, n);
                rebuild_ghosts(p, model.boundary);
            }
            find_pairs(p.x, p.h, w.pairs, 1);
            steps.kernel_volumes(p, model, w.pairs, w.g);   // (12.8)
            p.rho.segment(p.first, n) = p.m.segment(p.first, n) * w.g.omega.segment(p.first, n);   // (12.1)
        }
        // Ghosts and boundary particles: their sources' geometry, or the endless lattice's.
        if (model.boundary == Boundary::fixed) {
            if (start) {
                w.boundary_g.omega.setZero(p.size());
                w.boundary_g.E_inv.setZero(p.size());
                for (Index i = 0; i < p.size(); ++i)
                    if (!p.is_real(i))
                        with_kernel(model.kernel, [&](auto k) {
                            endless_lattice_geometry<decltype(k)>(p.m[i] / p.rho[i], p.h[i], w.boundary_g.omega[i],
                                                                  w.boundary_g.E_inv[i]);
                        });
            }
            for (Index i = 0; i < p.size(); ++i)
                if (!p.is_real(i)) {
                    w.g.omega[i] = w.boundary_g.omega[i];
                    w.g.E_inv[i] = w.boundary_g.E_inv[i];
                }
        } else if (has_ghosts(model.boundary)) {
            std::size_t g = 0;
            for (Index i = 0; i < p.size(); ++i) {
                if (p.is_real(i)) continue;
                const Index from = p.ghost_source[g++];
                w.g.omega[i] = w.g.omega[from];
                w.g.E_inv[i] = w.g.E_inv[from];
            }
        }
    }
    apply_equation_of_state(p, model.gamma);   // (6), (5)
    copy_state_to_ghosts(p, model.boundary);
}

std::optional<Breakdown> meshless_step(Particles& p, const Model& model, MeshlessWork& w, double dt,
                                       const MeshlessSteps& steps) {
    return checked_step(p, 1, [&] {
        steps.slopes(p, model, w);                 // (12.2) or (12.9)
        slopes_at_the_ends(p, model, w.s);
        steps.half_step(p, model, dt, w);          // (12.3)
        steps.face_fluxes(p, model, w);            // (12.4), (12.10), (12.11)
        steps.update(p, model, dt, w);             // (12.5), (12.6)
        refresh_meshless(p, model, w, steps, dt);  // (12.1), (12.8)
    });
}

namespace {
constexpr long snapshot_interval = 32;   // as the leap-frog's (sph/leapfrog.cpp)
}  // namespace

Run run_meshless(const Particles& start, const Model& model, const std::vector<double>& outputs,
                 const std::function<void(const Run&)>& at_output,
                 const std::function<void(const Particles&, double)>& after_step, const MeshlessSteps& steps) {
    Run run;
    run.p = start;
    MeshlessWork w;
    if (auto why = at_start([&] { refresh_meshless(run.p, model, w, steps, 0.0, true); })) {
        run.stop(*why);
        run.v = run.p.v;
        return run;
    }
    double t = 0.0;
    long taken = 0;
    Particles last_good = run.p;
    double t_good = 0.0;
    for (const double t_out : outputs) {
        const auto started = std::chrono::steady_clock::now();
        std::optional<Breakdown> why;
        while (t < t_out) {
            if (taken >= model.max_steps) {
                why = Breakdown{.kind = Breakdown::Kind::step_limit, .step = taken, .t = t};
                break;
            }
            const double dt_step = steps.time_step(run.p, model, w);   // (12.7)
            if (!(dt_step > model.dt_min)) {
                why = Breakdown{.kind = Breakdown::Kind::step_collapsed, .t = t, .dt = dt_step, .dt_min = model.dt_min};
                break;
            }
            const bool lands = t + dt_step >= t_out;
            const double dt = lands ? t_out - t : dt_step;
            if ((why = meshless_step(run.p, model, w, dt, steps))) {
                why->when = Breakdown::When::step_gone_back;
                why->step = taken + 1;
                why->t = t + dt;
                why->t_good = t_good;
                run.p = last_good;
                t = t_good;
                refresh_meshless(run.p, model, w, steps, 0.0, true);
                break;
            }
            t = lands ? t_out : t + dt;
            ++taken;
            if (taken % snapshot_interval == 0) {
                last_good = run.p;
                t_good = t;
            }
            if (after_step) after_step(run.p, t);
        }
        run.seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        run.t = t;
        run.steps = taken;
        run.v = run.p.v;
        if (why) {
            run.stop(*why);
            return run;
        }
        if (at_output) at_output(run);
    }
    return run;
}

}  // namespace sph
