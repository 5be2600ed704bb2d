// Lesson 02: particles, one Eigen array per quantity.
// The arrays hold the real particles and, on either side, the boundary
// particles; all stay ordered by x. Real particles are [first, last).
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

#include "sph/kernels.hpp"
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

    // Scenes add walls whose ghost particles are rebuilt from the real ones
    // at every step (src/sph/ghosts.hpp): a mirror image for a reflecting
    // wall, a shifted copy for periodic ends. Boundary particles of the
    // lessons' kind (ghosts = none) are set up once and keep their state.
    enum class Ghosts { none, mirror, periodic } ghosts = Ghosts::none;
    double wall_lo = 0.0, wall_hi = 0.0;
    std::vector<Index> ghost_source;   // per ghost, in array order: the real particle it copies
    // Scenes may let h follow the density, h_i = eta m_i / rho_i (eta > 0),
    // instead of keeping it fixed (eta = 0, the worksheet's way).
    double adaptive_eta = 0.0;
    int h_passes = 2;   // adaptive h: passes of h = eta m/rho per step (0: h lags a step)
    // Lesson 06: h_i and rho_i solved together (Newton-Raphson) with the
    // grad-h terms in the forces, instead of the passes above.
    bool grad_h = false;
    // Lesson 09: which kernel the density and the forces use.
    Kernel kernel = Kernel::m4;

    // Every per-particle array, for code that reorders or copies particles
    // (v_n is left out: it is worked out afresh at every step).
    std::array<Array*, 13> arrays() { return {&x, &v, &m, &rho, &eps, &h, &P, &c_s, &a, &deps, &Omega, &alpha, &div_v}; }

    Index size() const { return x.size(); }
    Index real_count() const { return last - first; }
    bool is_real(Index i) const { return i >= first && i < last; }
};

// How the ends of the tube are treated.
//   none:  the particle lattice simply stops. The end particles miss the
//          neighbours beyond the end and their density drops (to 1/2 of the
//          ambient value and less): a wall of low density that pushes inwards.
//   fixed: the lattice continues past each end for the reach of the kernel
//          with boundary particles that keep their initial state for ever.
//          The worksheet's waves never reach the ends (by t = 0.2 the fastest
//          is 0.2 from them), so the gas there stays in its initial state and
//          the fixed particles are exactly the rest of an undisturbed, longer
//          tube. (A reflecting wall would model a closed tube instead: a
//          different problem, needed once waves reach the ends.)
enum class Boundary { none, fixed };

// The worksheet's initial condition on N evenly spaced particles: rho, eps from
// eqs. (1), (2), v = 0, m_j = rho_j dx from eq. (3), h = h_over_dx * dx. The
// density is the initial state's; lesson 02's summation density replaces it.
Particles make_particles(const ShockTube& tube, int N, double h_over_dx, Boundary boundary);

// What that is made of, and what the scenes (src/sph/scene_run.hpp) use for
// other layouts: real particles at x (ascending) on the tube [x_lo, x_hi],
// each with its mass, the spacing of the lattice it sits on, and its state.
struct Lattice {
    double x_lo = 0.0, x_hi = 0.0;
    std::vector<double> x, m, spacing;
    std::vector<GasState> state;
};

// The particles of a lattice with h = h_over_dx times each one's spacing.
// With a fixed boundary the end lattices continue beyond x_lo and x_hi for
// as far as the kernel reaches (k spacing < 2h), with the end particles'
// mass, spacing and state.
Particles make_particles(const Lattice& lattice, double h_over_dx, Boundary boundary);

}  // namespace sph
