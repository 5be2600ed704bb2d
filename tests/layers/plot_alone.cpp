// Must compile: the plotting layer on its own (the control for
// plot_includes_solver.cpp, so that its failure means what it says).
#include "plot/figure.hpp"

plot::Figure figure() { return plot::Figure(10, 10); }
