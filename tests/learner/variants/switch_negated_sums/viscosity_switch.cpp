// A correct version of lesson 08's functions, written otherwise: the pair
// loop keeps minus the sums, which finish_divergence then divides by
// Omega rho as they are; the step with tau itself and the two rates' steps.
// The learner's checks must pass it.
#include "lessons/08_viscosity_switch/viscosity_switch.hpp"

namespace sph::plain {

void add_pair_divergence(Particles& p, Index i, Index j, double v_ij, double dW_i, double dW_j) {
    p.div_v[i] -= p.m[j] * v_ij * dW_i;   // - sum_j m_j v_ij dW_ij(h_i), so far
    p.div_v[j] -= p.m[i] * v_ij * dW_j;
}

void finish_divergence(Particles& p) {
    p.div_v /= p.Omega * p.rho;
}

void update_viscosity_switch(Particles& p, const Model& model, double dt) {
    const double alpha_max = model.viscosity.alpha;
    for (Index i = p.first; i < p.last; ++i) {
        const double tau = p.h[i] / (model.viscosity_switch.sigma * p.c_s[i]);
        const double relax = dt / tau;
        const double grow = p.div_v[i] < 0.0 ? -dt * p.div_v[i] : 0.0;
        p.alpha[i] = (p.alpha[i] + relax * model.viscosity_switch.alpha_min + grow * alpha_max) / (1.0 + relax + grow);
    }
}

}  // namespace sph::plain
