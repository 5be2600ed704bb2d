// Lesson 03 (support): the figures that lessons 03-05 share: a quantity of the
// particles against the exact solution, and the data behind it as CSV.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "plot/figure.hpp"
#include "io/csv.hpp"
#include "sph/particles.hpp"
#include "sph/riemann.hpp"

namespace sph {

enum class Quantity { rho, v, P, eps };

// Adds a panel: the exact solution at time t as a line (sampled finely on
// [x_lo, x_hi]) and the real particles as markers.
plot::Panel& add_solution_panel(plot::Figure& fig, const std::string& title, Quantity q, const Particles& p,
                                const Array& v, const ExactRiemann& exact, double t, double x_lo, double x_hi,
                                const std::string& particle_label = "SPH particles", plot::Rgb colour = plot::blue);

// The real particles' quantity q as one more series of markers on a panel
// (another run beside the first); v is the velocity to show for Quantity::v.
void add_particles(plot::Panel& panel, Quantity q, const Particles& p, const Array& v, const std::string& label,
                   plot::Rgb colour, float diameter = 4.0f);

// The same where there may be no exact solution (scenes): exact may be null.
plot::Panel& add_solution_panel(plot::Figure& fig, const std::string& title, Quantity q, const Particles& p,
                                const Array& v, const ExactRiemann* exact, double t, double x_lo, double x_hi,
                                const std::string& particle_label = "SPH particles", plot::Rgb colour = plot::blue);

// The real particles' x, rho, v, eps, P, h, m and the exact rho, v, P, eps at x
// (these four only where exact is not null).
void write_snapshot_csv(const std::filesystem::path& path, const Particles& p, const Array& v,
                        const ExactRiemann* exact, double t);
void write_snapshot_csv(const std::filesystem::path& path, const Particles& p, const Array& v,
                        const ExactRiemann& exact, double t);

}  // namespace sph
