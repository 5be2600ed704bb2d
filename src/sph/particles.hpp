// Lesson 02: particles, one Eigen array per quantity, and nothing else: every
// choice about how they are treated is the model's (sph/model.hpp).
// The arrays hold the real particles and, on either side, the boundary
// particles or ghosts; all stay ordered by x. Real particles are [first, last).
#pragma once

// GCC 12.0 to 12.2 (Debian 12 has 12.2) warns "may be used uninitialized"
// inside its own AVX-512 intrinsics, which leave the unused lanes of some
// instructions undefined on purpose (GCC bug 105593, fixed in 12.3). Eigen
// uses those intrinsics when built for a CPU with AVX-512. The warning is
// silenced for the lines of that header only: our own code keeps it.
#if defined(__GNUC__) && !defined(__clang__) && __GNUC__ == 12 && __GNUC_MINOR__ < 3 && defined(__AVX512F__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#include <immintrin.h>
#pragma GCC diagnostic pop
#endif
#include <Eigen/Core>

#include <array>
#include <vector>

#include "sph/model.hpp"
#include "sph/shock_tube.hpp"

namespace sph {

using Array = Eigen::ArrayXd;
using Index = Eigen::Index;

struct Particles {
    Array x;     // position
    Array v;     // velocity
    Array m;     // mass
    Array rho;   // density
    Array eps;   // specific internal energy
    Array h;     // smoothing length
    // Lesson 03 adds what the forces need and what they give:
    Array P;     // pressure, eq. (6)
    Array c_s;   // sound speed, eq. (5)
    Array a;     // acceleration dv/dt, eq. (8)
    Array deps;  // d eps / dt, eq. (12)
    // Lesson 05 adds the velocity at the current time, which the leap-frog
    // keeps only at half steps (eq. (9)).
    Array v_n;
    // Lesson 06 adds the grad-h factor of each particle,
    //   Omega_i = 1 - (dh_i/drho_i) sum_j m_j dW_ij(h_i)/dh_i,
    // 1 when h does not follow the density.
    Array Omega;
    // Lesson 08 adds each particle's own viscosity coefficient alpha_i (the
    // viscosity switch) and the velocity divergence that drives it.
    Array alpha;
    Array div_v;
    Index first = 0, last = 0;   // the real particles
    // The tube the real particles fill; reflecting and periodic boundaries
    // put their walls at its ends.
    double x_lo = 0.0, x_hi = 0.0;
    // Ghosts (reflecting or periodic boundaries, sph/ghosts.hpp), in array
    // order: the real particle each one copies.
    std::vector<Index> ghost_source;

    // Every per-particle array, for code that reorders or copies particles
    // (v_n is left out: it is worked out afresh at every step).
    std::array<Array*, 13> arrays() { return {&x, &v, &m, &rho, &eps, &h, &P, &c_s, &a, &deps, &Omega, &alpha, &div_v}; }

    Index size() const { return x.size(); }
    Index real_count() const { return last - first; }
    bool is_real(Index i) const { return i >= first && i < last; }
};

// Where the particles go: real particles at x (ascending) on the tube
// [x_lo, x_hi], each with its mass, the spacing of the lattice it sits on,
// and its state.
struct Lattice {
    double x_lo = 0.0, x_hi = 0.0;
    std::vector<double> x, m, spacing;
    std::vector<GasState> state;
};

// A stretch of uniform gas, [x_lo, x_hi] (a tube has two, a scene may have three).
struct Region {
    double x_lo, x_hi;
    GasState state;
};
std::vector<Region> regions(const ShockTube& tube);

// The worksheet's lattice: N evenly spaced particles on the regions' tube at
// the centres of N equal cells, x_j = x_lo + (j + 1/2) dx, each with the state
// of its region (x on a boundary belongs to the left one) and m_j = rho_j dx,
// eq. (3). The density jumps through the masses.
Lattice equal_spacing_lattice(const std::vector<Region>& regions, int N);

// N particles of as nearly one mass as whole numbers allow: each region gets
// its share of N by mass, evenly spaced, m = rho times its spacing. The
// density jumps through the spacing (lesson 06 says why that matters).
Lattice equal_mass_lattice(const std::vector<Region>& regions, int N);

// How the particles are laid out: one of the two lattices above.
enum class Layout { equal_spacing, equal_mass };
Lattice lattice(const std::vector<Region>& regions, int N, Layout layout);

// The particles of a lattice, with h = model.h_over_dx times each one's
// spacing, the density of its state (lesson 02's summation replaces it) and
// the model's ends: with fixed boundary particles the end lattices continue
// beyond x_lo and x_hi for as far as the kernel reaches (k spacing < 2h),
// with the end particles' mass, spacing and state.
Particles make_particles(const Lattice& lattice, const Model& model);

// The worksheet's particles (equal spacing) on a tube.
Particles make_particles(const ShockTube& tube, int N, const Model& model);

}  // namespace sph
