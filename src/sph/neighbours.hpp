// Lesson 02: who interacts with whom. Particles i and j interact when they are
// closer than the kernel's reach 2h (eq. (8): "the nearest neighbours, those
// within a distance of 2h"). With smoothing lengths that differ, a pair counts
// when either particle reaches the other: |x_i - x_j| < 2 max(h_i, h_j).
//
// In one dimension the particles stay ordered along x, so the neighbours of i
// to its right are i+1, i+2, ... up to the first one out of reach. Counting,
// offset by offset, the particles that reach their k-th neighbour finds how
// far that goes (O(N k) for k neighbours); the largest offset, k_max, is all
// the loops need. They visit the pairs
// (i, i+k) offset by offset, k = 1 ... k_max, each pair once. The few pairs in
// that band that are out of reach add exactly zero (W and dW vanish beyond
// 2h), so the sums are those over the interacting pairs, and each offset's
// loop runs over contiguous arrays, which the compiler vectorises.
#pragma once

#include <algorithm>
#include <vector>

#include "sph/kernel.hpp"
#include "sph/particles.hpp"

namespace sph {

struct Pairs {
    // The band's width varies along the tube (compressed gas has more
    // neighbours), so it is worked out per block of particles, and the loops
    // run over runs: the pairs (i, i + k) for begin <= i < end, one offset k
    // at a time.
    static constexpr Index block = 64;
    struct Run { Index k, begin, end; };
    std::vector<Run> runs;
    std::vector<std::size_t> block_runs;   // block b's runs: runs[block_runs[b]] ... runs[block_runs[b + 1] - 1]
    std::vector<Index> block_k;            // block b's farthest offset
    Index k_max = 0;   // the widest band
    Index count = 0;   // how many pairs interact
    bool one_h = false; // every particle has the same h (the loops then share one kernel value)
    int threads = 1;   // OpenMP threads of the step, for the pair loops and the passes over particles (1: none)
    // Per-pair terms of one run, reused by the loops: no allocation per step.
    Array work_a, work_b, work_c, work_d, work_e, work_f, work_g;

    // Calls work(run) for every run, chunk by chunk (32 blocks, 2048
    // particles): the even chunks first, then the odd ones, each chunk's
    // blocks in order. A chunk's pairs reach at most into the next chunk
    // (k <= block), so chunks of one parity write disjoint particles and may
    // run in parallel, and every particle's sums are made in the same order
    // whatever the number of threads: the results do not depend on it.
    static constexpr Index chunk = 32;   // blocks
    template <class Work>
    void for_each_run(Work work) const {
        const Index blocks = Index(block_runs.size()) - 1, chunks = (blocks + chunk - 1) / chunk;
        auto do_chunk = [&](Index c) {
            const std::size_t first = block_runs[std::size_t(c * chunk)];
            const std::size_t last = block_runs[std::size_t(std::min(blocks, (c + 1) * chunk))];
            for (std::size_t r = first; r < last; ++r) work(runs[r]);
        };
        for (Index parity = 0; parity < 2; ++parity) {
            if (threads > 1 && k_max <= block) {
#pragma omp parallel for schedule(static) num_threads(threads)
                for (Index c = parity; c < chunks; c += 2) do_chunk(c);
            } else {   // the same order without starting threads
                for (Index c = parity; c < chunks; c += 2) do_chunk(c);
            }
        }
    }
};

inline bool interacting(const Array& x, const Array& h, Index i, Index j) {
    return std::abs(x[i] - x[j]) < kernel_support * std::max(h[i], h[j]);
}

// Throws std::runtime_error naming the first out-of-order particle when x is
// not sorted (particles that overtook each other: the flow broke down).
Pairs find_pairs(const Array& x, const Array& h);

// The same into an existing Pairs, keeping its work arrays.
void find_pairs(const Array& x, const Array& h, Pairs& pairs);

}  // namespace sph
