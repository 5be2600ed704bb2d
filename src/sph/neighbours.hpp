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

#include "sph/kernel_reach.hpp"
#include "sph/particles.hpp"

namespace sph {

// One interacting pair, i < j (so x_i < x_j): what the lessons' plain sums
// loop over, each pair once, adding to both particles.
struct Pair {
    Index i, j;
};

struct Pairs {
    // The band's width varies along the tube (compressed gas has more
    // neighbours), so it is worked out per block of particles, and the loops
    // run over ranges: the pairs (i, i + k) for begin <= i < end, one offset k
    // at a time.
    static constexpr Index block = 64;
    struct Range { Index k, begin, end; };
    std::vector<Range> ranges;
    std::vector<std::size_t> block_ranges;   // block b's ranges: ranges[block_ranges[b]] ... ranges[block_ranges[b + 1] - 1]
    std::vector<Index> block_k;              // block b's farthest offset
    std::vector<double> block_reach;         // how far block b's search looks: no pair of it interacts farther apart
    std::vector<double> block_h;             // (find_pairs' own: block b's largest h,
    std::vector<Index> window;               // and the blocks of a sliding maximum over them)
    Index k_max = 0;    // the widest band
    Index particles = -1;  // how many particles the ranges are for (-1: none listed yet)
    bool one_h = false; // every particle has the same h (the loops then share one kernel value)
    long generation = 0;   // how many times find_pairs has filled these (so that a list made from them knows when it is old)

    // What the loops that use these pairs keep from call to call, so that a
    // step allocates nothing. Per particle:
    struct Scratch {
        Array inv_h;         // 1 / h_i
        Array P_over_rho2;   // P_i / (Omega_i rho_i^2), each particle's part of the pressure force (Omega = 1 but in lesson 06)
        Array held_rho;      // the boundary particles' density, kept through the density sum
        Array v_sig;         // the signal speed of the time step
        Array dt_limit;      // each particle's own step limit
        Array trial_rho, trial_drho_dh;   // lesson 06's first sums, at each particle's h before the solve
        Array pressure_weight;            // lesson 11: x_i = (gamma - 1) m_i eps_i, each particle's share of the summed P
        Array trial_P, trial_dP_dh;       // lesson 11's first sums of P and dP/dh
        Array settled;                    // 1 where the first sums already give h within the tolerance
        Array gamma1_eps;                 // lesson 11: (gamma - 1) eps_i, the other particle's factor in a pair's force
        std::array<Array, 8> slope_sums;   // lesson 10: each side's sums for the slopes (sph/godunov.cpp)
        std::array<Array, 3> slopes;       // and the limited slopes of rho, v, P
        // ... and per pair (i, i + k) of one range, at index i:
        Array pair_W;        // W_ij, when one h serves both (density)
        Array pair_force;    // the force factor F_ij: a_i -= m_j F_ij, a_j += m_i F_ij
        Array pair_heat_j;   // what the pair adds to j's d eps / dt, per unit m_i
        Array pair_div_v_j;  // v_ij dW_ij(h_j), j's part of the velocity divergence
        Array pair_v_sig;    // the pair's signal speed
        Array deps_before;   // per particle: d eps/dt of the step before (the trapezoid energy update)
        std::vector<Pair> pair_list;       // the pairs one by one, for the lessons' plain sums (list_pairs below),
        long pair_list_generation = -1;    // ... made from the pairs of this generation
    } scratch;

    // Calls work(range) for every range, chunk by chunk (32 blocks, 2048
    // particles): the even chunks first, then the odd ones, each chunk's
    // blocks in order. A chunk's pairs reach at most into the next chunk
    // (k <= block), so chunks of one parity write disjoint particles and may
    // run in parallel on `threads` threads, and every particle's sums are
    // made in the same order whatever the number of threads: the results do
    // not depend on it.
    static constexpr Index chunk = 32;   // blocks
    template <class Work>
    void for_each_range(int threads, Work work) const {
        const Index blocks = Index(block_ranges.size()) - 1, chunks = (blocks + chunk - 1) / chunk;
        auto do_chunk = [&](Index c) {
            const std::size_t first = block_ranges[std::size_t(c * chunk)];
            const std::size_t last = block_ranges[std::size_t(std::min(blocks, (c + 1) * chunk))];
            for (std::size_t r = first; r < last; ++r) work(ranges[r]);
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

// Do particles i and j interact? Either reaches the other.
inline bool interacting(const double* x, const double* h, Index i, Index j) {
    return std::abs(x[i] - x[j]) < kernel_support * std::max(h[i], h[j]);
}
inline bool interacting(const Array& x, const Array& h, Index i, Index j) { return interacting(x.data(), h.data(), i, j); }

// The interacting pairs of the band `pairs` (found with these x and h), one
// by one, in the band's order, into `list` (no allocation once sized).
void list_pairs(const Pairs& pairs, const Array& x, const Array& h, std::vector<Pair>& list);

// The same in pairs.scratch.pair_list, made once for each time find_pairs
// filled `pairs` (the density sum and the forces of a step share it).
const std::vector<Pair>& pair_list(Pairs& pairs, const Array& x, const Array& h);

// Throws BrokeDown (a std::runtime_error, sph/breakdown.hpp) naming the
// first out-of-order particle when x is not sorted (particles that
// overtook each other: the flow broke down).
// threads: as for the step (sph/parallel.hpp); the pairs do not depend on them.
Pairs find_pairs(const Array& x, const Array& h, int threads = 1);

// The same into an existing Pairs, keeping its scratch arrays, and starting
// from its bands: each block is checked where its band ended and searched
// again only where that fails (the same pairs as a search from nothing,
// for any x and h, quicker where they changed little since the last call).
void find_pairs(const Array& x, const Array& h, Pairs& pairs, int threads = 1);

}  // namespace sph
