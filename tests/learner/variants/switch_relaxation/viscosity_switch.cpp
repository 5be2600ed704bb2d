// A correct version of lesson 08's functions, written otherwise: j's share
// of the sums as v_ji dW_ji, the divergence particle by particle, and the
// implicit step as a relaxation towards the equilibrium alpha of the step's
// rates, alpha_eq + (alpha - alpha_eq) / (1 + k dt). The learner's checks
// must pass it.
#include <algorithm>

#include "lessons/08_viscosity_switch/viscosity_switch.hpp"

namespace sph::plain {

void add_pair_divergence(Particles& p, Index i, Index j, double v_ij, double dW_i, double dW_j) {
    const double v_ji = -v_ij, dW_ji = -dW_j;   // j's side: both change sign
    p.div_v[i] += p.m[j] * v_ij * dW_i;
    p.div_v[j] += p.m[i] * v_ji * dW_ji;
}

void finish_divergence(Particles& p) {
    for (Index i = 0; i < p.size(); ++i) p.div_v[i] = -p.div_v[i] / p.Omega[i] / p.rho[i];
}

void update_viscosity_switch(Particles& p, const Model& model, double dt) {
    const ViscositySwitch& s = model.viscosity_switch;
    for (Index i = p.first; i < p.last; ++i) {
        const double decay = s.sigma * p.c_s[i] / p.h[i];           // 1 / tau
        const double source = std::max(-p.div_v[i], 0.0);
        const double k = decay + source;                             // d alpha/dt = -k (alpha - alpha_eq)
        const double alpha_eq = (decay * s.alpha_min + source * model.viscosity.alpha) / k;
        p.alpha[i] = alpha_eq + (p.alpha[i] - alpha_eq) / (1.0 + k * dt);
    }
}

}  // namespace sph::plain
