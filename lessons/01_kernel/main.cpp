// Lesson 01: the smoothing kernel W(r, h), eq. (10), and what it does to the
// worksheet's density step. The kernel and the interpolant are this lesson's
// own functions, in kernel.cpp beside this file.
//
//   build/bin/lesson01_kernel [FIGURES_DIR]
//
// Figures: lesson01_kernel.png (W and dW/dr, with the source's misprint),
//          lesson01_interpolant.png (the initial density step smoothed by W).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "course/lesson_main.hpp"
#include "lessons/01_kernel/kernel.hpp"
#include "plot/figure.hpp"
#include "sph/shock_tube.hpp"

constexpr int N = 200;                                 // coarse, so that the smoothing is visible
constexpr double h_over_dx[] = {1.2, 2.0, 4.0};        // a few smoothing lengths
constexpr int samples = 2001;                          // points on each curve

int main(int argc, char** argv) {
    return sph::run_lesson(argc, argv, [](const std::filesystem::path& figures) {
        // The kernel in units of h: W h and dW/dr h^2 against q = r / h.
        std::vector<double> q, Wh, dWh2, misprint;
        for (int k = 0; k < samples; ++k) {
            q.push_back(-2.5 + 5.0 * k / (samples - 1));
            Wh.push_back(sph::plain::W(q.back(), 1.0));
            dWh2.push_back(sph::plain::dW(q.back(), 1.0));
            const double a = std::abs(q.back());   // the source's second branch, (2 - q^3) / 4
            misprint.push_back(a >= 1.0 && a < 2.0 ? 2.0 / 3.0 * 0.25 * (2.0 - a * a * a) : std::nan(""));
        }
        plot::Figure kernel(1400, 620, 2);
        kernel.metadata = {{"Lesson", "01"}, {"Kernel", "M4 cubic spline, eq. (10)"}};
        auto& pW = kernel.add_panel("The kernel, eq. (10)", "q = r / h", "W(r, h) · h");
        pW.add(plot::line("M4 cubic spline", q, Wh, plot::blue, 3.0f));
        pW.add(plot::line("as printed: (2 − q³)/4 for 1 ≤ q < 2", q, misprint, plot::vermilion, 2.0f));
        pW.y.min = -1.2;
        pW.y.max = 1.0;
        auto& pdW = kernel.add_panel("Its derivative", "q = r / h", "dW/dr · h²");
        pdW.add(plot::line("dW/dr", q, dWh2, plot::blue, 3.0f));
        pdW.legend = plot::Corner::bottom_right;
        plot::save_png(kernel, figures / "lesson01_kernel.png");

        // The worksheet's particles: evenly spaced, m_j = rho_j dx, eq. (3).
        const auto& tube = sph::worksheet_tube;
        const double dx = (tube.x_max - tube.x_min) / N;
        const std::vector<double> x_j = sph::lattice_positions(tube, N);
        std::vector<double> m_j, rho_j;
        for (double x : x_j) {
            rho_j.push_back(tube.state_at(x).rho);                  // (1)
            m_j.push_back(rho_j.back() * dx);                        // (3)
        }
        const auto label = [](double h_over_dx) {
            char text[64];
            std::snprintf(text, sizeof text, "Σ m_j W(x − x_j, h), h = %.1f dx", h_over_dx);
            return std::string(text);
        };
        plot::Figure smooth(1400, 1160, 2);
        smooth.metadata = {{"Lesson", "01"}, {"N", std::to_string(N)}, {"h/dx", "1.2 2 4"}};
        auto& whole = smooth.add_panel("The whole tube", "x", "ρ");
        auto& zoom = smooth.add_panel("Near the interface", "x", "ρ");
        // The plateaus up close: the density over its side's value, where the
        // lattice sum's bias shows (the worksheet notes give it; lesson 01's
        // test holds the sum to them).
        auto& left = smooth.add_panel("The left plateau, closely", "x", "ρ / ρ_L");
        auto& right = smooth.add_panel("The right plateau, closely", "x", "ρ / ρ_R");
        const plot::Rgb colours[] = {plot::orange, plot::blue, plot::green};
        std::vector<double> xs_whole, xs_zoom, step_whole, step_zoom;
        for (int k = 0; k < samples; ++k) {
            xs_whole.push_back(-0.55 + 1.1 * k / (samples - 1));
            xs_zoom.push_back(-0.06 + 0.12 * k / (samples - 1));
            step_whole.push_back(std::abs(xs_whole.back()) > 0.5 ? 0.0 : tube.state_at(xs_whole.back()).rho);
            step_zoom.push_back(tube.state_at(xs_zoom.back()).rho);
        }
        whole.add(plot::line("", xs_whole, step_whole, plot::black, 2.0f));
        zoom.add(plot::line("exact step", xs_zoom, step_zoom, plot::black, 2.0f));
        std::vector<double> plateau_x[2];   // the left and the right plateau
        std::vector<std::vector<double>> plateau[2];   // rho / ambient there, for each h
        for (int c = 0; c < 3; ++c) {
            const double h = h_over_dx[c] * dx;
            std::vector<double> rho_whole, rho_zoom;
            for (double x : xs_whole) rho_whole.push_back(sph::plain::interpolate_density(x, x_j, m_j, h));
            for (double x : xs_zoom) rho_zoom.push_back(sph::plain::interpolate_density(x, x_j, m_j, h));
            whole.add(plot::line("", xs_whole, rho_whole, colours[c], 2.5f));   // legend: right panel
            zoom.add(plot::line(label(h_over_dx[c]), xs_zoom, rho_zoom, colours[c], 2.5f));
            for (int side = 0; side < 2; ++side) {
                const double lo = side == 0 ? -0.3 : 0.2, ambient = side == 0 ? tube.left.rho : tube.right.rho;
                std::vector<double> xs, ratio;
                for (int k = 0; k < samples; ++k) {
                    xs.push_back(lo + 0.1 * k / (samples - 1));
                    ratio.push_back(sph::plain::interpolate_density(xs.back(), x_j, m_j, h) / ambient);
                }
                plateau_x[side] = xs;
                plateau[side].push_back(ratio);
            }
        }
        // Two smoothing lengths may give the same curve (2 dx and 4 dx both
        // give exactly 1): a curve that a later one repeats is drawn wider,
        // under it, so that none hides another. The range comes from the
        // curves (whatever h/dx the lesson is given), with room below them
        // for the legend.
        double ratio_lo = 1.0, ratio_hi = 1.0;
        for (int side = 0; side < 2; ++side) {
            auto& panel = side == 0 ? left : right;
            for (int c = 0; c < 3; ++c) {
                const auto& ratio = plateau[side][std::size_t(c)];
                int repeated = 0;
                for (int later = c + 1; later < 3; ++later) {
                    const auto& other = plateau[side][std::size_t(later)];
                    double apart = 0.0;
                    for (std::size_t k = 0; k < ratio.size(); ++k) apart = std::max(apart, std::abs(other[k] - ratio[k]));
                    repeated += apart < 1e-5;   // 1e-5: under a tenth of a pixel on this panel's scale
                }
                panel.add(plot::line(label(h_over_dx[c]), plateau_x[side], ratio, colours[c], 2.5f + 4.5f * float(repeated)));
                ratio_lo = std::min(ratio_lo, *std::min_element(ratio.begin(), ratio.end()));
                ratio_hi = std::max(ratio_hi, *std::max_element(ratio.begin(), ratio.end()));
            }
        }
        const double span = std::max(ratio_hi - ratio_lo, 1e-3);
        for (auto* panel : {&left, &right}) {
            panel->y.min = ratio_lo - 1.2 * span;
            panel->y.max = ratio_hi + 0.3 * span;
            panel->legend = plot::Corner::bottom_right;
        }
        std::vector<double> x_zoom_particles, rho_zoom_particles;
        for (int j = 0; j < N; ++j)
            if (std::abs(x_j[j]) < 0.06) { x_zoom_particles.push_back(x_j[j]); rho_zoom_particles.push_back(rho_j[j]); }
        zoom.add(plot::markers("particles (x_j, ρ_j)", x_zoom_particles, rho_zoom_particles, plot::grey, 7.0f));
        whole.y.min = zoom.y.min = 0.0;
        whole.y.max = 1.2;
        zoom.y.max = 1.6;   // room for the legend above the curves and particles
        zoom.x.min = -0.06;
        zoom.x.max = 0.06;
        zoom.legend = plot::Corner::top_right;
        plot::save_png(smooth, figures / "lesson01_interpolant.png");
        std::printf("lesson01: kernel and interpolant figures written to %s\n", figures.c_str());
    });
}
