#include "sph/neighbours.hpp"

#include <stdexcept>
#include <string>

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
    // No pair can be farther apart than the largest reach.
    const double reach_max = kernel_support * h.maxCoeff();
    pairs.k_max = 0;
    pairs.count = 0;
    pairs.runs.clear();
    pairs.block_runs.assign(1, 0);
    // With one h for all, particle i's neighbours to the right end just before
    // the first particle out of reach, and that end only moves right as i
    // does: one pass of two pointers, O(N). Otherwise each pair is tested.
    const bool one_h = pairs.one_h = n > 0 && (h == h[0]).all();
    Index reach_end = 0;   // one_h: the first particle out of reach of i
    for (Index begin = 0; begin < n; begin += Pairs::block) {
        const Index end = std::min(n, begin + Pairs::block);
        Index k_block = 0;   // the farthest neighbour of any particle in the block
        for (Index i = begin; i < end; ++i) {
            if (one_h) {
                reach_end = std::max(reach_end, i + 1);
                while (reach_end < n && x[reach_end] - x[i] < reach_max) ++reach_end;
                pairs.count += reach_end - 1 - i;
                k_block = std::max(k_block, reach_end - 1 - i);
                continue;
            }
            for (Index j = i + 1; j < n && x[j] - x[i] < reach_max; ++j)
                if (interacting(x, h, i, j)) {
                    ++pairs.count;
                    k_block = std::max(k_block, j - i);
                }
        }
        for (Index k = 1; k <= k_block; ++k) pairs.runs.push_back({k, begin, std::min(end, n - k)});
        pairs.block_runs.push_back(pairs.runs.size());
        pairs.k_max = std::max(pairs.k_max, k_block);
    }
}

}  // namespace sph
