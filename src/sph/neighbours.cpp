#include "sph/neighbours.hpp"

#include <algorithm>
#include <cmath>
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

namespace {
// How far each block's search must look. A pair (i, j), i < j, interacts
// when x_j - x_i < kernel_support max(h_i, h_j), so never farther apart
// than kernel_support h_max; kernel_support times the largest h of block b's
// own particles and of every particle within that distance on its right is
// then as far as any pair of block b reaches. Where h varies (the
// dense gas of a shock tube next to the rarefied), that is much nearer than
// the tube's largest h. The largest h over a window of blocks that slides to
// the right: a queue of blocks whose h decreases (the sliding maximum).
// The band each block ends up with is the same; only the search stops
// sooner.
void find_block_reach(const Array& x, const Array& h, Pairs& pairs, Index blocks, bool one_h, double reach_max) {
    auto& reach = pairs.block_reach;
    reach.assign(std::size_t(blocks), reach_max);
    if (one_h || !std::isfinite(reach_max)) return;
    const Index n = x.size();
    auto& block_h = pairs.block_h;
    block_h.resize(std::size_t(blocks));
    for (Index b = 0; b < blocks; ++b) {
        const Index begin = b * Pairs::block, end = std::min(n, begin + Pairs::block);
        block_h[std::size_t(b)] = h.segment(begin, end - begin).maxCoeff();
    }
    auto& window = pairs.window;
    window.clear();
    std::size_t head = 0;
    // The block of the last particle in reach is the last block whose first
    // particle is in reach (x is sorted): one comparison a block.
    Index next = 0, reached = 0;   // the next block to enter the window; the last block in reach so far
    for (Index b = 0; b < blocks; ++b) {
        const Index end = std::min(n, (b + 1) * Pairs::block);
        const double limit = x[end - 1] + reach_max;
        while (reached + 1 < blocks && x[(reached + 1) * Pairs::block] < limit) ++reached;
        const Index last = std::max(b, reached);
        for (; next <= last; ++next) {
            while (window.size() > head && block_h[std::size_t(window.back())] <= block_h[std::size_t(next)]) window.pop_back();
            window.push_back(next);
            head = std::min(head, window.size() - 1);
        }
        while (window[head] < b) ++head;
        reach[std::size_t(b)] = kernel_support * block_h[std::size_t(window[head])];
    }
}

// Block b's band: the farthest offset k at which one of its particles
// interacts. Because x is sorted, once no particle of the block reaches its
// k-th neighbour on the right, none reaches a farther one either: the
// search ends there. Each offset is one branch-free count over the block (it
// vectorises); with one h, in reach is interacting.
Index search_block(const Array& x, const Array& h, Index b, double reach, bool one_h) {
    const Index n = x.size(), begin = b * Pairs::block, end = std::min(n, begin + Pairs::block);
    Index k_block = 0;
    for (Index k = 1; begin < std::min(end, n - k); ++k) {
        const Index stop = std::min(end, n - k);
        Index in_reach = 0, interact = 0;
        for (Index i = begin; i < stop; ++i) in_reach += x[i + k] - x[i] < reach;
        if (in_reach == 0) break;
        if (one_h) {
            interact = in_reach;
        } else {
            for (Index i = begin; i < stop; ++i) interact += interacting(x, h, i, i + k);
        }
        if (interact > 0) k_block = k;
    }
    return k_block;
}

// Would search_block end at k_old for these (sorted) x and h? It would if a
// pair at k_old interacts and no particle reaches its (k_old + 1)-th
// neighbour: a pair that interacts is in reach, and in reach at one offset
// is in reach at every nearer one, so the search passes every offset up to
// k_old and stops at the next. Two counts in place of the search's two or
// three per offset.
bool band_holds(const Array& x, const Array& h, Index b, double reach, bool one_h, Index k_old) {
    const Index n = x.size(), begin = b * Pairs::block, end = std::min(n, begin + Pairs::block);
    if (k_old > 0) {
        const Index stop = std::min(end, n - k_old);
        Index interact = 0;
        if (one_h) {
            for (Index i = begin; i < stop; ++i) interact += x[i + k_old] - x[i] < reach;
        } else {
            for (Index i = begin; i < stop; ++i) interact += interacting(x, h, i, i + k_old);
        }
        if (interact == 0) return false;
    }
    const Index k = k_old + 1, stop = std::min(end, n - k);
    Index in_reach = 0;
    for (Index i = begin; i < stop; ++i) in_reach += x[i + k] - x[i] < reach;
    return in_reach == 0;   // (no particle has a k-th neighbour: the search stops there too)
}

// The ranges from the blocks' bands: (k, begin, end) for k = 1 ... band.
void list_ranges(Pairs& pairs, Index n) {
    const Index blocks = Index(pairs.block_k.size());
    pairs.k_max = 0;
    pairs.ranges.clear();
    pairs.block_ranges.assign(1, 0);
    for (Index b = 0; b < blocks; ++b) {
        const Index begin = b * Pairs::block, end = std::min(n, begin + Pairs::block), k_block = pairs.block_k[std::size_t(b)];
        for (Index k = 1; k <= k_block; ++k) pairs.ranges.push_back({k, begin, std::min(end, n - k)});
        pairs.block_ranges.push_back(pairs.ranges.size());
        pairs.k_max = std::max(pairs.k_max, k_block);
    }
    pairs.particles = n;
}
}  // namespace

void find_pairs(const Array& x, const Array& h, Pairs& pairs, int threads) {
    // Block by block. From one search to the next (a step, or one of lesson
    // 06's passes for h) the particles move a little and h changes a
    // little, so the band a block had is almost always the band it has:
    // each block is checked at the end of the band of the last search
    // (band_holds, which holds for any sorted x and h, so nothing is
    // assumed of where they came from) and searched only where that fails;
    // a block new to these pairs starts from a band of 0. Blocks are
    // independent, so threads (sph/parallel.hpp) may share them; the ranges
    // are then listed in order. The order of x is counted on the way.
    const Index n = x.size(), blocks = (n + Pairs::block - 1) / Pairs::block;
    pairs.block_k.resize(std::size_t(blocks), 0);   // the farthest neighbour of any particle in the block
    const double h_max = n > 0 ? h.maxCoeff() : 0.0;   // no pair can be farther apart than the largest reach
    pairs.one_h = n > 0 && h.minCoeff() == h_max;
    find_block_reach(x, h, pairs, blocks, pairs.one_h, kernel_support * h_max);
    Index disorder = 0, changed = 0;   // how many x[i + 1] < x[i] (must be none); blocks whose band changed
    for_each_piece(0, blocks, threads, [&](Index first_block, Index last_block) {
        Index my_disorder = 0, my_changed = 0;
        for (Index b = first_block; b < last_block; ++b) {
            const double reach = pairs.block_reach[std::size_t(b)];
            Index& k_block = pairs.block_k[std::size_t(b)];
            if (band_holds(x, h, b, reach, pairs.one_h, k_block)) continue;
            const Index found = search_block(x, h, b, reach, pairs.one_h);
            my_changed += found != k_block;
            k_block = found;
        }
        for (Index i = first_block * Pairs::block, stop = std::min(n - 1, last_block * Pairs::block); i < stop; ++i)
            my_disorder += !(x[i + 1] - x[i] >= 0.0);
#pragma omp atomic
        disorder += my_disorder;
#pragma omp atomic
        changed += my_changed;
    }, Pairs::block);
    ++pairs.generation;
    if (changed > 0 || pairs.particles != n) list_ranges(pairs, n);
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
