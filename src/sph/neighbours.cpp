#include "sph/neighbours.hpp"

#include <stdexcept>
#include <string>

#include "sph/breakdown.hpp"
#include "sph/parallel.hpp"

namespace sph {

Pairs find_pairs(const Array& x, const Array& h, int threads) {
    Pairs pairs;
    find_pairs(x, h, pairs, threads);
    return pairs;
}

void find_pairs(const Array& x, const Array& h, Pairs& pairs, int threads) {
    const Index n = x.size();
    // No pair can be farther apart than the largest reach.
    const double h_max = n > 0 ? h.maxCoeff() : 0.0, reach_max = kernel_support * h_max;
    const bool one_h = pairs.one_h = n > 0 && h.minCoeff() == h_max;
    // Block by block, offset by offset: the pairs (i, i + k) of the block's
    // particles i. Because x is sorted, once no particle of the block reaches
    // its k-th neighbour on the right, none reaches a farther one either: the
    // block's band ends there. Each offset is one branch-free count over the
    // block (it vectorises); with one h, in reach is interacting. Blocks are
    // independent, so threads (sph/parallel.hpp) may share them; the ranges
    // are then listed in order.
    const Index blocks = (n + Pairs::block - 1) / Pairs::block;
    pairs.block_k.resize(std::size_t(blocks));   // the farthest neighbour of any particle in the block
    Index disorder = 0, count = 0;              // how many x[i + 1] < x[i] (must be none); pairs
    for_each_piece(0, blocks, threads, [&](Index first_block, Index last_block) {
        Index my_disorder = 0, my_count = 0;
        for (Index b = first_block; b < last_block; ++b) {
            const Index begin = b * Pairs::block, end = std::min(n, begin + Pairs::block);
            Index k_block = 0;
            for (Index k = 1; begin < std::min(end, n - k); ++k) {
                const Index stop = std::min(end, n - k);
                Index in_reach = 0, interact = 0;
                if (k == 1) {   // and the order, on the way
                    for (Index i = begin; i < stop; ++i) {
                        const double dx = x[i + 1] - x[i];
                        in_reach += dx < reach_max;
                        my_disorder += !(dx >= 0.0);
                    }
                } else {
                    for (Index i = begin; i < stop; ++i) in_reach += x[i + k] - x[i] < reach_max;
                }
                if (in_reach == 0) break;
                if (one_h) {
                    interact = in_reach;
                } else {
                    for (Index i = begin; i < stop; ++i) interact += interacting(x, h, i, i + k);
                }
                my_count += interact;
                if (interact > 0) k_block = k;
            }
            pairs.block_k[std::size_t(b)] = k_block;
        }
#pragma omp atomic
        disorder += my_disorder;
#pragma omp atomic
        count += my_count;
    }, Pairs::block);
    pairs.count = count;
    ++pairs.generation;
    pairs.k_max = 0;
    pairs.ranges.clear();
    pairs.block_ranges.assign(1, 0);
    for (Index b = 0; b < blocks; ++b) {
        const Index begin = b * Pairs::block, end = std::min(n, begin + Pairs::block), k_block = pairs.block_k[std::size_t(b)];
        for (Index k = 1; k <= k_block; ++k) pairs.ranges.push_back({k, begin, std::min(end, n - k)});
        pairs.block_ranges.push_back(pairs.ranges.size());
        pairs.k_max = std::max(pairs.k_max, k_block);
    }
    if (disorder > 0)
        for (Index i = 1; i < n; ++i)
            if (!(x[i] >= x[i - 1]))
                throw BrokeDown({.kind = Breakdown::Kind::out_of_order, .particle = long(i), .x = x[i],
                                 .x_before = x[i - 1]});
}

void list_pairs(const Pairs& pairs, const Array& x, const Array& h, std::vector<Pair>& list) {
    list.clear();
    for (const auto [k, begin, end] : pairs.ranges)
        for (Index i = begin; i < end; ++i)
            if (interacting(x, h, i, i + k)) list.push_back({i, i + k});
}

const std::vector<Pair>& pair_list(Pairs& pairs, const Array& x, const Array& h) {
    auto& s = pairs.scratch;
    if (s.pair_list_generation != pairs.generation) {
        list_pairs(pairs, x, h, s.pair_list);
        s.pair_list_generation = pairs.generation;
    }
    return s.pair_list;
}

}  // namespace sph
