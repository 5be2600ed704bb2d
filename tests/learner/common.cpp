#include "common.hpp"

#include <cmath>

namespace sph::judge {

Particles blank(Index n, Index first, Index last) {
    Particles p;
    for (Array* a : p.arrays()) a->setZero(n);
    p.v_n.setZero(n);
    p.Omega.setOnes(n);
    p.first = first;
    p.last = last;
    return p;
}

Sums StandIn::sums() {
    return {.forces = [this](Particles& p, const Array& v_n) {
                forces_calls.push_back({p.x, v_n, int(density_x.size())});
                for (Index i = 0; i < p.size(); ++i) {
                    p.a[i] = p.is_real(i) ? A(p.x[i]) : 0.0;
                    p.deps[i] = p.is_real(i) ? D(p.x[i]) : 0.0;
                }
            },
            .density = [this](Particles& p) {
                density_x.push_back(p.x);
                p.rho.setOnes();
                p.P.setOnes();
                p.c_s.setOnes();
            }};
}

std::string list(const Array& a, Index begin, Index end) {
    std::string s;
    for (Index i = begin; i < end; ++i) s += (i > begin ? ", " : "") + show(a[i]);
    return s;
}

}  // namespace sph::judge
