#include "sph/ghosts.hpp"

#include <algorithm>

#include "sph/kernel_reach.hpp"

namespace sph {
namespace {

void rotate_real(Particles& p, bool last_to_front) {
    for (Array* a : p.arrays()) {
        double* b = a->data() + p.first;
        double* e = a->data() + p.last;
        if (last_to_front) std::rotate(b, e - 1, e);
        else std::rotate(b, b + 1, e);
    }
}

}  // namespace

void rebuild_ghosts(Particles& p, Boundary boundary) {
    if (!has_ghosts(boundary)) return;
    const double L = p.x_hi - p.x_lo;
    // Particles that left a periodic tube come back at the other end.
    if (boundary == Boundary::periodic) {
        while (p.x[p.last - 1] >= p.x_hi) { p.x[p.last - 1] -= L; rotate_real(p, true); }
        while (p.x[p.first] < p.x_lo) { p.x[p.first] += L; rotate_real(p, false); }
    }
    const Index n = p.real_count();
    const double reach = kernel_support * p.h.segment(p.first, n).maxCoeff();
    // Sources: the real particles within reach of each wall (periodic: of the
    // opposite wall, since they reappear there).
    std::vector<Index> left, right;   // real indices (0-based among the real particles)
    const bool mirror = boundary == Boundary::reflecting;
    for (Index k = 0; k < n; ++k) {
        const double x = p.x[p.first + k];
        if (mirror ? x - p.x_lo < reach : p.x_hi - x < reach) left.push_back(k);
        if (mirror ? p.x_hi - x < reach : x - p.x_lo < reach) right.push_back(k);
    }
    // Ghosts in x order: the mirror images of the left sources run backwards.
    if (mirror) std::reverse(left.begin(), left.end());
    else std::sort(left.begin(), left.end());
    if (mirror) std::reverse(right.begin(), right.end());
    const Index nl = Index(left.size()), nr = Index(right.size()), total = nl + n + nr;
    // Each ghost's source, in the new numbering (the real particles after the nl left ghosts).
    std::vector<Index> sources;
    sources.reserve(std::size_t(nl + nr));
    for (const Index k : left) sources.push_back(nl + k);
    for (const Index k : right) sources.push_back(nl + k);

    // Usually the ghosts have the same sources as before (they change only
    // when a particle comes within reach of a wall or leaves it): then the
    // ghosts are written where they are, with the values a new copy would
    // hold, and nothing is allocated or moved. Otherwise a new copy, with
    // the ghosts in their new places.
    const bool same_places = p.first == nl && p.last == nl + n && p.size() == total && p.ghost_source == sources;
    Particles fresh;
    Particles& q = same_places ? p : fresh;
    const auto from_arrays = p.arrays(), to_arrays = q.arrays();
    auto copy_real = [&](Index to, Index from) {
        for (std::size_t k = 0; k < to_arrays.size(); ++k) (*to_arrays[k])[to] = (*from_arrays[k])[from];
    };
    if (!same_places) {
        q.x_lo = p.x_lo;
        q.x_hi = p.x_hi;
        q.first = nl;
        q.last = nl + n;
        for (Array* a : to_arrays) a->setZero(total);
        for (Index k = 0; k < n; ++k) copy_real(nl + k, p.first + k);
        q.ghost_source = sources;
    }
    auto add_ghost = [&](Index to, Index k, double x) {
        copy_real(to, p.first + k);   // from the real particle k (in p's numbering)
        q.x[to] = x;
        if (mirror) q.v[to] = -q.v[to];
        if (mirror) q.a[to] = -q.a[to];
        q.deps[to] = 0.0;
    };
    for (Index g = 0; g < nl; ++g) {
        const Index k = left[g];
        const double x = p.x[p.first + k];
        add_ghost(g, k, mirror ? 2.0 * p.x_lo - x : x - L);
    }
    for (Index g = 0; g < nr; ++g) {
        const Index k = right[g];
        const double x = p.x[p.first + k];
        add_ghost(nl + n + g, k, mirror ? 2.0 * p.x_hi - x : x + L);
    }
    if (!same_places) p = std::move(fresh);
}

namespace {
template <class F>
void for_each_ghost(Particles& p, F f) {
    Index g = 0;
    for (Index i = 0; i < p.size(); ++i) {
        if (p.is_real(i)) continue;
        f(i, p.ghost_source[std::size_t(g++)]);
    }
}
}  // namespace

void copy_state_to_ghosts(Particles& p, Boundary boundary) {
    if (!has_ghosts(boundary)) return;
    for_each_ghost(p, [&](Index i, Index s) {
        p.rho[i] = p.rho[s];
        p.eps[i] = p.eps[s];
        p.P[i] = p.P[s];
        p.c_s[i] = p.c_s[s];
    });
}

void copy_acceleration_to_ghosts(Particles& p, Boundary boundary) {
    if (!has_ghosts(boundary)) return;
    const double sign = boundary == Boundary::reflecting ? -1.0 : 1.0;
    for_each_ghost(p, [&](Index i, Index s) { p.a[i] = sign * p.a[s]; });
}

}  // namespace sph
