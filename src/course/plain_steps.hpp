// The lessons' own functions put together (lessons/NN_topic/*.cpp): what the
// lesson programs run, and the definition that the solver's fast loops are
// tested against (the lesson tests, for every option of the model).
//
// Each sum below loops over the neighbour list, pair by pair, and calls the
// function of each lesson whose option the model switches on: lesson 01's
// kernel or lesson 09's, lesson 02's density sum or lesson 06's solve for h,
// lesson 03's pair force or lesson 06's grad-h one, lesson 04's Pi_ij (with
// lesson 08's alpha_ij), lesson 07's conduction, lesson 08's divergence,
// lesson 10's Godunov pair, or lesson 11's summed pressure, its h and its
// pair force and conduction. Lesson 12's meshless scheme has a step of its
// own (sph/meshless.hpp), whose parts plain_meshless_steps() makes of the
// lesson's functions. The updates are lesson 03's symplectic Euler and
// lesson 05's leap-frog and eq. (4). What no lesson writes comes from the
// solver: the neighbour search, the ghosts, the signal time step and each
// pair's Riemann problem.
#pragma once

#include <functional>

#include "sph/integrate.hpp"
#include "sph/meshless.hpp"
#include "sph/model.hpp"
#include "sph/neighbours.hpp"
#include "sph/particles.hpp"
#include "sph/steps.hpp"

namespace sph {

// The Steps of sph/steps.hpp made of the lessons' functions.
const Steps& plain_steps();

// Lesson 12: the parts of a meshless step (sph/meshless.hpp) made of the
// lesson's functions, (12.2)-(12.11).
const MeshlessSteps& plain_meshless_steps();

// Its sums, for the tests that hold the fast loops to them. pairs: found
// with the particles' positions and h (its scratch holds the pair list).
void plain_summation_density(Particles& p, const Model& model, Pairs& pairs);
void plain_forces(Particles& p, const Model& model, Pairs& pairs, const Array& v_n);

// The worksheet's tube on N particles, evenly spaced (the worksheet's) or of
// equal mass, with the model, to t = 0.2 by the leap-frog, stopping at the
// worksheet's figure times on the way (at_output sees each), with the
// lessons' functions (the steps given). Throws std::runtime_error with the
// diagnosis if the flow breaks down.
Run run_worksheet_tube(const Model& model, int N, Layout layout, const std::function<void(const Run&)>& at_output = {},
                       const Steps& steps = plain_steps());

}  // namespace sph
