#include "sph/viscosity_switch.hpp"

#include <algorithm>

namespace sph {

void start_viscosity_switch(Particles& p, const Model& model) {
    p.alpha = Array::Constant(p.size(), model.viscosity.alpha);
    p.div_v = Array::Zero(p.size());
}

void update_viscosity_switch(Particles& p, const Model& model, double dt) {
    const double alpha_max = model.viscosity.alpha;
    const double alpha_min = model.viscosity_switch.alpha_min, sigma = model.viscosity_switch.sigma;
    for (Index i = p.first; i < p.last; ++i) {
        const double inv_tau = sigma * p.c_s[i] / p.h[i];
        const double compression = std::max(0.0, -p.div_v[i]);
        p.alpha[i] = (p.alpha[i] + dt * (alpha_min * inv_tau + compression * alpha_max)) /
                     (1.0 + dt * inv_tau + dt * compression);
    }
}

}  // namespace sph
