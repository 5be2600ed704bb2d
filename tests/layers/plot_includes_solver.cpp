// Must not compile: the plotting layer includes a solver header. The
// "layers" test builds this file against sph_plot and passes only when the
// compiler cannot find the header (CMakeLists.txt, sph_layer).
#include "plot/figure.hpp"
#include "sph/kernel.hpp"

double wrong_way() { return sph::W(0.0, 1.0); }
