// Lesson 12: meshless finite mass (Hopkins 2015, MNRAS 450, 53). Each
// particle is a cell of fixed mass; the faces between the cells move with
// the velocity v* of the Riemann problem across them, so that no mass
// crosses them, and the momentum P* and energy P* v* that do change the
// cells they part. In one dimension, with each cell's faces halfway to its
// two neighbours (the nearest form), that is a Lagrangian finite-volume
// scheme; with every pair within the kernel's reach sharing a face of the
// area the kernel gives it (the kernel form), it is Hopkins's scheme, which
// carries to two and three dimensions unchanged.
#include "lessons/12_meshless/meshless.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "lessons/01_kernel/not_written.hpp"
#include "sph/godunov.hpp"

namespace sph::plain {

void nearest_slopes(const Particles& p, CellSlopes& s) {
    // BEGIN SOLUTION: nearest_slopes, each particle's limited slopes of rho, v and P, eq. (12.2)
    const Index n = p.size();
    const Array* q[3] = {&p.rho, &p.v, &p.P};
    Array* out[3] = {&s.rho, &s.v, &s.P};
    for (int c = 0; c < 3; ++c) {
        out[c]->setZero(n);   // the first and the last particle have one neighbour: no slope
        for (Index i = 1; i + 1 < n; ++i) {
            const double dq_L = ((*q[c])[i] - (*q[c])[i - 1]) / (p.x[i] - p.x[i - 1]);
            const double dq_R = ((*q[c])[i + 1] - (*q[c])[i]) / (p.x[i + 1] - p.x[i]);
            (*out[c])[i] = minmod(minmod(2.0 * dq_L, 2.0 * dq_R), 0.5 * (dq_L + dq_R));   // (12.2), MC
        }
    }
    // END SOLUTION
}

void half_step(const Particles& p, const CellSlopes& s, double gamma, double dt, HalfStep& q) {
    // BEGIN SOLUTION: half_step, each particle's rho, v, P half a step on, eq. (12.3)
    const Index n = p.size();
    q.rho.resize(n);
    q.v.resize(n);
    q.P.resize(n);
    for (Index i = 0; i < n; ++i) {
        const double rho_h = p.rho[i] - 0.5 * dt * p.rho[i] * s.v[i];          // (12.3)
        const double v_h = p.v[i] - 0.5 * dt * s.P[i] / p.rho[i];
        const double P_h = p.P[i] - 0.5 * dt * gamma * p.P[i] * s.v[i];
        const bool gas = is_gas(rho_h, P_h);   // rho^ > 0 and P^ > 0
        q.rho[i] = gas ? rho_h : p.rho[i];
        q.v[i] = gas ? v_h : p.v[i];
        q.P[i] = gas ? P_h : p.P[i];
    }
    // END SOLUTION
}

Star nearest_face(const Particles& p, const HalfStep& q, const CellSlopes& s, Index l, RiemannSolver solver,
                  double gamma) {
    // BEGIN SOLUTION: nearest_face, the Riemann problem at the face between l and l + 1, eq. (12.4)
    const Index r = l + 1;
    const double half_l = 0.5 * p.m[l] / p.rho[l], half_r = 0.5 * p.m[r] / p.rho[r];   // V/2, each side
    const Primitive L{q.rho[l] + s.rho[l] * half_l, q.v[l] + s.v[l] * half_l, q.P[l] + s.P[l] * half_l};
    const Primitive R{q.rho[r] - s.rho[r] * half_r, q.v[r] - s.v[r] * half_r, q.P[r] - s.P[r] * half_r};
    return star_state(solver, gamma, physical_or(L, {q.rho[l], q.v[l], q.P[l]}),   // (12.4)
                      physical_or(R, {q.rho[r], q.v[r], q.P[r]}));
    // END SOLUTION
}

void nearest_face_rates(const Particles& p, const HalfStep& q, const CellSlopes& s, RiemannSolver solver, double gamma,
                        FaceRates& f) {
    // BEGIN SOLUTION: nearest_face_rates, what each real cell's two faces do to it, eqs. (12.5), (12.6)
    const Index n = p.size();
    for (Array* a : {&f.dmom, &f.dE, &f.dV, &f.u}) a->setZero(n);
    Star left = nearest_face(p, q, s, p.first - 1, solver, gamma);   // the first real cell's left face
    for (Index i = p.first; i < p.last; ++i) {
        const Star right = nearest_face(p, q, s, i, solver, gamma);
        f.dmom[i] = -(right.p - left.p);                        // (12.5)
        f.dE[i] = -(right.p * right.u - left.p * left.u);       // (12.5)
        f.dV[i] = right.u - left.u;                             // (12.6)
        f.u[i] = 0.5 * (left.u + right.u);                      // (12.6)
        left = right;
    }
    // END SOLUTION
}

void nearest_update(Particles& p, const FaceRates& f, double dt) {
    // BEGIN SOLUTION: nearest_update, each real cell one step on, eqs. (12.5), (12.6), (12.1)
    for (Index i = p.first; i < p.last; ++i) {
        const double v_new = p.v[i] + dt * f.dmom[i] / p.m[i];          // (12.5)
        const double v_bar = 0.5 * (p.v[i] + v_new);
        p.eps[i] += dt * (f.dE[i] - v_bar * f.dmom[i]) / p.m[i];        // (12.5), less the kinetic energy's change
        p.v[i] = v_new;
        const double V_new = p.m[i] / p.rho[i] + dt * f.dV[i];          // (12.6)
        p.x[i] += dt * f.u[i];                                          // (12.6)
        p.rho[i] = p.m[i] / V_new;                                      // (12.1)
    }
    // END SOLUTION
}

double cell_time_step(const Particles& p, double gamma, double cfl) {
    // BEGIN SOLUTION: cell_time_step, the step of eq. (12.7)
    const auto waves = [&](Index l) {   // the face between l and l + 1, the particles' own states
        return hllc_waves(gamma, {p.rho[l], p.v[l], p.P[l]}, {p.rho[l + 1], p.v[l + 1], p.P[l + 1]});
    };
    double dt = std::numeric_limits<double>::infinity();
    for (Index i = p.first; i < p.last; ++i) {
        const double V_i = p.m[i] / p.rho[i];
        const double approach = std::max(0.0, p.v[i - 1] - p.v[i + 1]);                      // the neighbours closing in
        const double s_i = cell_signal_speed(p.v[i], p.c_s[i], waves(i - 1), waves(i), approach);   // the fastest wave into i
        dt = std::min(dt, cfl * V_i / s_i);                                              // (12.7)
    }
    return dt;
    // END SOLUTION
}

void kernel_volumes(const Particles& p, const std::vector<Pair>& pairs, KernelFunction W, KernelGeometry& g) {
    // BEGIN SOLUTION: kernel_volumes, omega_i and 1/E_i, eq. (12.8)
    const Index n = p.size();
    g.omega.resize(n);
    Array moment = Array::Zero(n);   // sum_j (x_j - x_i)^2 W(x_i - x_j, h_i)
    for (Index i = 0; i < n; ++i) g.omega[i] = W(0.0, p.h[i]);   // i's own share
    for (const auto [i, j] : pairs) {
        const double x_ij = p.x[i] - p.x[j];
        const double W_i = W(x_ij, p.h[i]), W_j = W(x_ij, p.h[j]);
        g.omega[i] += W_i;                                   // (12.8)
        g.omega[j] += W_j;
        moment[i] += x_ij * x_ij * W_i;
        moment[j] += x_ij * x_ij * W_j;
    }
    g.E_inv.resize(n);
    for (Index i = 0; i < n; ++i) g.E_inv[i] = moment[i] > 0.0 ? g.omega[i] / moment[i] : 0.0;   // 1/E_i, (12.9)
    // END SOLUTION
}

void kernel_gradients(const Particles& p, const std::vector<Pair>& pairs, KernelFunction W, const KernelGeometry& g,
                      CellSlopes& s) {
    // BEGIN SOLUTION: kernel_gradients, each particle's limited gradients over all its neighbours, eq. (12.9)
    const Index n = p.size();
    const Array* q[3] = {&p.rho, &p.v, &p.P};
    Array* out[3] = {&s.rho, &s.v, &s.P};
    // i sees j where j's weight is not too small against i's own (sph::seen_weight).
    const auto sees = [&](Index i, Index j) { return W(p.x[i] - p.x[j], p.h[i]) >= seen_weight * W(0.0, p.h[i]); };
    Array reach = Array::Zero(n);   // half the distance to the farthest neighbour i sees
    for (const auto [i, j] : pairs) {
        const double x_ij = p.x[i] - p.x[j];
        if (sees(i, j)) reach[i] = std::max(reach[i], 0.5 * std::abs(x_ij));
        if (sees(j, i)) reach[j] = std::max(reach[j], 0.5 * std::abs(x_ij));
    }
    for (int c = 0; c < 3; ++c) {
        const Array& q_c = *q[c];
        Array sum = Array::Zero(n), least = q_c, largest = q_c;
        for (const auto [i, j] : pairs) {
            const double x_ji = p.x[j] - p.x[i], dq = q_c[j] - q_c[i];
            const double W_i = W(-x_ji, p.h[i]), W_j = W(-x_ji, p.h[j]);
            sum[i] += dq * x_ji * W_i;   // (q_j - q_i)(x_j - x_i) W_ij(h_i)
            sum[j] += dq * x_ji * W_j;   // (q_i - q_j)(x_i - x_j) W_ij(h_j): the same product
            if (sees(i, j)) {
                least[i] = std::min(least[i], q_c[j]);
                largest[i] = std::max(largest[i], q_c[j]);
            }
            if (sees(j, i)) {
                least[j] = std::min(least[j], q_c[i]);
                largest[j] = std::max(largest[j], q_c[i]);
            }
        }
        out[c]->resize(n);
        for (Index i = 0; i < n; ++i) {
            const double g_i = g.E_inv[i] * sum[i] / g.omega[i];                        // (12.9)
            (*out[c])[i] = bj_limited(g_i, q_c[i], least[i], largest[i], reach[i]);   // (12.9), limited
        }
    }
    // END SOLUTION
}

double face_area(const Particles& p, const KernelGeometry& g, Index i, Index j, KernelFunction W) {
    // BEGIN SOLUTION: face_area, the effective area A_ij of the face between i and j, eq. (12.10)
    const double x_ij = p.x[i] - p.x[j];
    const double V_i = 1.0 / g.omega[i], V_j = 1.0 / g.omega[j];
    const double psi_j_at_i = -x_ij * W(x_ij, p.h[i]) * g.E_inv[i] / g.omega[i];   // psi~_j(x_i)
    const double psi_i_at_j = x_ij * W(x_ij, p.h[j]) * g.E_inv[j] / g.omega[j];    // psi~_i(x_j)
    return V_i * psi_j_at_i - V_j * psi_i_at_j;                                       // (12.10)
    // END SOLUTION
}

void kernel_face_rates(const Particles& p, const std::vector<Pair>& pairs, KernelFunction W, const KernelGeometry& g,
                       const HalfStep& q, const CellSlopes& s, const Godunov& godunov, double gamma, FaceRates& f) {
    // BEGIN SOLUTION: kernel_face_rates, what every face does to its two particles, eq. (12.11)
    const Index n = p.size();
    f.dmom.setZero(n);
    f.dE.setZero(n);
    for (const auto [i, j] : pairs) {   // i left of j
        const double A_ij = face_area(p, g, i, j, W);                      // (12.10)
        const Side left{p.x[i], q.rho[i], q.v[i], q.P[i], s.rho[i], s.v[i], s.P[i]};
        const Side right{p.x[j], q.rho[j], q.v[j], q.P[j], s.rho[j], s.v[j], s.P[j]};
        const Star star = pair_star(godunov, gamma, left, right);          // P*_ij, v*_ij at the midpoint
        f.dmom[i] -= star.p * A_ij;                                        // (12.11)
        f.dmom[j] += star.p * A_ij;
        f.dE[i] -= star.p * star.u * A_ij;
        f.dE[j] += star.p * star.u * A_ij;
    }
    // END SOLUTION
}

void kernel_update(Particles& p, const FaceRates& f, double dt) {
    // BEGIN SOLUTION: kernel_update, each real particle one step on, eq. (12.5) and its drift
    for (Index i = p.first; i < p.last; ++i) {
        const double v_new = p.v[i] + dt * f.dmom[i] / p.m[i];          // (12.5)
        const double v_bar = 0.5 * (p.v[i] + v_new);
        p.eps[i] += dt * (f.dE[i] - v_bar * f.dmom[i]) / p.m[i];        // (12.5)
        p.v[i] = v_new;
        p.x[i] += dt * v_bar;                                           // with the gas
    }
    // END SOLUTION
}

}  // namespace sph::plain
