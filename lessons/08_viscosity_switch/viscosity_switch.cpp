// Lesson 08: a viscosity switch. Lesson 04's alpha = 1 everywhere is needed
// only at the shock; elsewhere it smears whatever moves. Each particle
// carries its own alpha_i, which grows where the gas is compressed (div v <
// 0) and decays to alpha_min over a few h crossed by sound. Taking the
// equation implicitly keeps alpha_i within [alpha_min, alpha_max] for any
// dt: the new value is a weighted mean of the old one, alpha_min and
// alpha_max, with positive weights.
#include "lessons/08_viscosity_switch/viscosity_switch.hpp"

#include <algorithm>

#include "lessons/01_kernel/not_written.hpp"

namespace sph::plain {

void add_pair_divergence(Particles& p, Index i, Index j, double v_ij, double dW_i, double dW_j) {
    // BEGIN SOLUTION: add_pair_divergence, the sums of div v
    // HINT: p.div_v[i] += m_j v_ij dW_i and p.div_v[j] += m_i v_ij dW_j (v_ji dW_ji = v_ij dW_ij: each its own h).
    p.div_v[i] += p.m[j] * v_ij * dW_i;
    p.div_v[j] += p.m[i] * v_ij * dW_j;   // v_ji dW_ji = v_ij dW_ij
    // END SOLUTION
}

void finish_divergence(Particles& p) {
    // BEGIN SOLUTION: finish_divergence, div v_i from its sum
    // HINT: div v_i = -sum_i / (Omega_i rho_i), for every particle (Eigen arrays divide element by element).
    p.div_v = -p.div_v / (p.Omega * p.rho);
    // END SOLUTION
}

void update_viscosity_switch(Particles& p, const Model& model, double dt) {
    // BEGIN SOLUTION: update_viscosity_switch, alpha_i one step on
    // HINT: for each real particle: 1/tau = sigma c_s / h, S = max(0, -div v), with alpha_max = model.viscosity.alpha and
    // HINT: alpha_min, sigma from model.viscosity_switch; alpha = (alpha + dt (alpha_min / tau + S alpha_max)) / (1 + dt / tau + dt S).
    const double alpha_max = model.viscosity.alpha;
    const double alpha_min = model.viscosity_switch.alpha_min, sigma = model.viscosity_switch.sigma;
    for (Index i = p.first; i < p.last; ++i) {
        const double inv_tau = sigma * p.c_s[i] / p.h[i];
        const double compression = std::max(0.0, -p.div_v[i]);
        p.alpha[i] = (p.alpha[i] + dt * (alpha_min * inv_tau + compression * alpha_max)) /
                     (1.0 + dt * inv_tau + dt * compression);
    }
    // END SOLUTION
}

}  // namespace sph::plain
