#include "sph/viscosity_switch.hpp"

#include <algorithm>

namespace sph {

void start_viscosity_switch(Particles& p, const Viscosity& visc) {
    p.alpha = Array::Constant(p.size(), visc.alpha);
    p.div_v = Array::Zero(p.size());
}

void update_viscosity_switch(Particles& p, const Viscosity& visc, double dt) {
    for (Index i = p.first; i < p.last; ++i) {
        const double inv_tau = visc.sigma * p.c_s[i] / p.h[i];
        const double compression = std::max(0.0, -p.div_v[i]);
        p.alpha[i] = (p.alpha[i] + dt * (visc.alpha_min * inv_tau + compression * visc.alpha)) /
                     (1.0 + dt * inv_tau + dt * compression);
    }
}

}  // namespace sph
