// Lesson 12 (the reference line of `sph bench`): what a user would pick
// instead of a particle method for a shock tube, an Eulerian finite-volume
// scheme on a uniform grid. MUSCL-Hancock in primitive variables (van Leer
// 1984; Toro, "Riemann Solvers and Numerical Methods for Fluid Dynamics",
// section 14.4): each cell's slopes of rho, u and p limited by MC, the
// cell's two edge states carried half a step on by the Euler equations in
// their primitive form, then Godunov's update of the conserved (rho, rho u,
// E) by the fluxes at the faces, the Riemann problem between two edge
// states sampled at the face (x/t = 0): HLLC's flux (Toro 10.26, 10.39), or
// the exact solver's state there. The step is CFL dx / max(|u| + c).
//
// The ends are transmissive (two cells beyond each copy the end cell), which
// is right while no wave reaches them. The grid's cells are equal volumes;
// its L1 error, the mean of |rho_i - rho_exact(x_i)| over the cells' centres
// (sph::l1_density_error), is volume-weighted, where the same mean over
// equal-mass particles is mass-weighted (worksheet/speed.md says what that
// changes).
#pragma once

#include <vector>

#include "sph/model.hpp"
#include "sph/particles.hpp"
#include "sph/riemann.hpp"
#include "sph/riemann_solvers.hpp"
#include "sph/stepping.hpp"

namespace sph {

// The conserved flux through a face at rest, (rho u, rho u^2 + p, (E + p) u),
// of the Riemann problem between L and R: HLLC's (its star states from
// hllc_waves), or the exact solution's state at the face.
struct ConservedFlux {
    double mass, momentum, energy;
};
ConservedFlux face_flux(RiemannSolver solver, double gamma, const Primitive& L, const Primitive& R);

// N equal cells on the tube's regions (x_lo to x_hi, each cell the state of
// the region holding its centre), stepped to each of the output times
// (ascending; the last is the end time) at the given CFL with the solver's
// fluxes. The Run's particles are the cells: x their centres, m = rho dx,
// rho, v, eps, P, c_s and h = dx; first = 0, last = N. Stops with
// Run::stopped at a state that is not a gas or a step that collapses.
Run run_finite_volume(const std::vector<Region>& regions, int N, double gamma, double cfl,
                      const std::vector<double>& outputs, RiemannSolver solver = RiemannSolver::hllc);

}  // namespace sph
