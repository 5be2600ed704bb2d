// The optional threads of a step (OpenMP), for the passes over particles.
// The pair loops have their own scheme (Pairs::for_each_range); this is for
// the plain passes: the half kick, the drift, P/rho^2, the equation of state,
// the checks and the time step.
//
// Each thread takes one contiguous piece of the particles, about the same
// piece in every pass and every step (and about the half the pair loops give
// it), and so finds its particles in its own core's cache. (A pass left on
// one thread after a threaded one runs slower on this machine: half of its
// arrays were last written by the other core.)
// A pass computes each particle from its own values, and the reductions
// made from the pieces (a minimum, a count) do not depend on the order:
// the results are the same, to the last bit, for any number of threads.
// Pieces meet at multiples of 64 particles (Eigen's arrays start on a
// 64-byte boundary), so that each particle goes through the same code in
// Eigen's loops, the vector loop or the scalar steps before and after it,
// whatever the split: the two need not round alike. (They do not for
// Eigen's AVX-512 square root, an estimate in the vector loop and the exact
// root in the scalar steps; the equation of state does without it.)
#pragma once

#include <algorithm>

#ifdef _OPENMP
#include <omp.h>
#endif

#include "sph/particles.hpp"

namespace sph {

// Below this many particles per thread, starting the threads costs more
// than they save (a start costs as much as a pass over thousands of
// particles).
constexpr Index min_particles_per_thread = 4096;

// Calls f(b, e) for pieces [b, e) that together make [begin, end): one call
// on one thread, or one piece on each of `threads` threads. The items are
// particles, or groups of `per_item` particles (the neighbour search's
// blocks).
template <class F>
void for_each_piece(Index begin, Index end, int threads, F f, Index per_item = 1) {
#ifdef _OPENMP
    if (threads > 1 && (end - begin) * per_item >= min_particles_per_thread * threads) {
        const Index quantum = std::max(Index(1), 64 / per_item);   // pieces meet at multiples of 64 particles
        auto split = [&](Index t, Index T) {
            if (t == 0) return begin;
            if (t == T) return end;
            return std::clamp((begin + (end - begin) * t / T) / quantum * quantum, begin, end);
        };
#pragma omp parallel num_threads(threads)
        {
            const Index t = omp_get_thread_num(), T = omp_get_num_threads();
            f(split(t, T), split(t + 1, T));
        }
        return;
    }
#endif
    (void)threads;
    (void)per_item;
    f(begin, end);
}

}  // namespace sph
