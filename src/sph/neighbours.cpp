#include "sph/neighbours.hpp"

#include <stdexcept>
#include <string>

#include "sph/kernel.hpp"

namespace sph {

Pairs find_pairs(const Array& x, const Array& h) {
    Pairs pairs;
    find_pairs(x, h, pairs);
    return pairs;
}

void find_pairs(const Array& x, const Array& h, Pairs& pairs) {
    const Index n = x.size();
    for (Index i = 1; i < n; ++i)
        if (!(x[i] >= x[i - 1]))
            throw std::runtime_error("particles out of order: x[" + std::to_string(i) + "] = " +
                                     std::to_string(x[i]) + " < x[" + std::to_string(i - 1) +
                                     "] = " + std::to_string(x[i - 1]));
    pairs.i.clear();
    pairs.j.clear();
    // No pair can be farther apart than the largest reach.
    const double reach_max = kernel_support * h.maxCoeff();
    for (Index i = 0; i < n; ++i) {
        for (Index j = i + 1; j < n && x[j] - x[i] < reach_max; ++j) {
            if (x[j] - x[i] < kernel_support * std::max(h[i], h[j])) {
                pairs.i.push_back(i);
                pairs.j.push_back(j);
            }
        }
    }
}

}  // namespace sph
