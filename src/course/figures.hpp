// Lesson 03 (support): the figures that lessons 03-05 share: a quantity of the
// particles against the exact solution, and the data behind it as CSV.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "plot/apng.hpp"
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

// The tube in motion: the density of the real particles, and the exact
// solution where there is one, as an animated PNG (plot::Animation) of
// `frames` frames after the one at t = 0, evenly spaced to t_end. Call
// record() after every step (it keeps a copy of x and rho when t has reached
// the next frame's time, and nothing otherwise: the run is not changed), then
// save(), which draws every frame on the axes they all share.
class DensityFilm {
public:
    DensityFilm(std::string name, double t_end, int frames, const ExactRiemann* exact);
    void record(const Particles& p, double t);
    int frames() const { return int(shots_.size()); }
    // Each frame shows frame_ms milliseconds, the last 1.5 s.
    void save(const std::filesystem::path& path, const plot::PngText& metadata, int frame_ms = 80) const;

private:
    struct Shot {
        double t;
        std::vector<double> x, rho;
    };
    std::string name_;
    double t_end_;
    int frames_;
    const ExactRiemann* exact_;
    std::vector<Shot> shots_;
    int next_ = 0;   // the frame to record next
};

}  // namespace sph
