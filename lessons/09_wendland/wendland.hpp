// Lesson 09: a second kernel, Wendland's C2 function, the lesson's own
// functions (wendland.cpp beside this file; the solver's pair loops have
// their own, src/sph/kernels.hpp, tested equal to them).
#pragma once

namespace sph::plain {

// The 1D Wendland C2 kernel (Wendland 1995; Dehnen & Aly 2012, MNRAS 425,
// 1068, table 1), with the same reach 2h as M4, q = |r| / h:
//   W_C2(r, h) = 5/(8h) (1 - q/2)^3 (1 + 3q/2)   for q < 2, else 0.
double W_C2(double r, double h);

// Its derivative dW_C2/dr (odd in r, like lesson 01's dW).
double dW_C2(double r, double h);

}  // namespace sph::plain
