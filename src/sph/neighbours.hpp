// Lesson 02: who interacts with whom. Particles i and j interact when they are
// closer than the kernel's reach 2h (eq. (8): "the nearest neighbours, those
// within a distance of 2h"). With smoothing lengths that differ, a pair counts
// when either particle reaches the other: |x_i - x_j| < 2 max(h_i, h_j).
//
// In one dimension the particles stay ordered along x, so the neighbours of i
// to its right are i+1, i+2, ... up to the first one out of reach: a sorted
// sweep finds every pair once, in O(N k) for k neighbours, with no tree and no
// cell list.
#pragma once

#include <vector>

#include "sph/particles.hpp"

namespace sph {

// Each interacting pair once, i < j.
struct Pairs {
    std::vector<Index> i, j;
    std::size_t size() const { return i.size(); }
};

// Throws std::runtime_error naming the first out-of-order particle when x is
// not sorted (particles that overtook each other: the flow broke down).
Pairs find_pairs(const Array& x, const Array& h);

// The same into an existing list, reusing its storage: no allocation once the
// list has grown to size (the solver's loop calls this every step).
void find_pairs(const Array& x, const Array& h, Pairs& pairs);

}  // namespace sph
