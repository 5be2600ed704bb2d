// Lesson 06: a smoothing length that follows the density, solved together
// with it.
//
// Each particle's h is tied to its own density,
//   h_i = eta m_i / rho_i                      (1D: eta times the spacing m/rho)
// and its density is the sum of lesson 02 taken with that h,
//   rho_i = sum_j m_j W(x_i - x_j, h_i).
// Both at once: a root of f(h) = eta m_i / h - sum_j m_j W(x_ij, h), found by
// Newton-Raphson from the h of the step before, with bisection whenever a
// Newton step would leave the bracket that f's signs have established. In
// the same sum comes the grad-h factor
//   Omega_i = 1 - (dh_i/drho_i) sum_j m_j dW(x_ij, h_i)/dh_i
//           = 1 + (h_i / rho_i) sum_j m_j dW(x_ij, h_i)/dh_i,
// which says how much of a change in rho_i the change of h_i takes back;
// lesson 06's forces divide by it (Price 2012, J. Comput. Phys. 231, 759,
// section on variable smoothing lengths).
#pragma once

#include "sph/model.hpp"
#include "sph/neighbours.hpp"
#include "sph/particles.hpp"

namespace sph {

// The Newton-Raphson tolerance: stop when the summed density and eta m / h
// agree to this fraction. Newton converges quadratically and starts from the
// last step's h, so it takes few sums per particle a step (lesson 06 prints
// the mean, the most and the bisections; its book page quotes them). 1e-6 is
// far below the smallest error the course measures and far above round-off.
constexpr double h_tolerance = 1e-6;

// Lesson 11's tolerance for h from the summed pressure (|h P - eta x| below
// it times eta x): tighter, because there the run is not converged at 1e-6.
// On Sod's tube (N = 800, pressure_energy_model()) the L1 and the blip move
// between 1e-6 and 1e-7, and then not at all down to 1e-12; the worksheet's
// run is the same at every one of these. Issue 25's spike solved to 1e-9,
// and so does the lesson.
constexpr double pressure_h_tolerance = 1e-9;

struct SmoothingStats {
    long sums = 0;         // density sums made, over all particles
    int most_iterations = 0;
    long bisections = 0;

    SmoothingStats& operator+=(const SmoothingStats& o) {
        sums += o.sums;
        most_iterations = most_iterations > o.most_iterations ? most_iterations : o.most_iterations;
        bisections += o.bisections;
        return *this;
    }
};

// Solves h, rho and Omega of every real particle (eta = model.h_over_dx,
// with model.kernel), starting from their current h; boundary particles and
// ghosts keep theirs. Throws BrokeDown (sph/breakdown.hpp) naming the
// particle if no root is found. The fast way: the first sum of every particle, at its
// current h, in the pair loops of `pairs` (found with those h, so every
// neighbour within 2h is among them); Newton goes on from there particle by
// particle only where that sum is not yet within tolerance. The lesson's own
// solve, particle by particle (lessons/06_adaptive_h/smoothing_length.cpp),
// is the definition it is tested against (round-off apart, the sums being
// made in another order).
//
// Lesson 11 (model.pressure_energy()): h follows the summed pressure instead,
// h_i P_i = eta (gamma - 1) m_i eps_i with P_i = sum_j (gamma - 1) m_j eps_j
// W(x_ij, h_i), by the same Newton iteration; it sets h, P, rho (summed at
// that h) and Omega_i = 1 + (h_i / P_i) dP_i/dh_i
// (lessons/11_pressure_energy/pressure_energy.cpp is its definition).
SmoothingStats solve_smoothing_lengths(Particles& p, const Model& model, Pairs& pairs);

}  // namespace sph
