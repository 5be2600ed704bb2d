// Lesson 01 (support): figures made of panels, each with axes, nice-number
// ticks, labels, a title, a legend, line series and marker series.
//
//   plot::Figure fig(1200, 800);
//   auto& p = fig.add_panel("Density at t = 0", "x", "ρ");
//   p.add(plot::line("exact", x, rho, plot::black));
//   p.add(plot::markers("SPH particles", x_i, rho_i, plot::blue));
//   plot::save_png(fig, "figures/figure1_density.png");
#pragma once

#include <deque>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "plot/image.hpp"
#include "plot/png.hpp"
#include "plot/text.hpp"

namespace plot {

// The Okabe-Ito colours: distinct for colour-blind readers and in grey print.
inline constexpr Rgb black{0, 0, 0};
inline constexpr Rgb blue{0, 114, 178};
inline constexpr Rgb orange{230, 159, 0};
inline constexpr Rgb vermilion{213, 94, 0};
inline constexpr Rgb green{0, 158, 115};
inline constexpr Rgb sky{86, 180, 233};
inline constexpr Rgb purple{204, 121, 167};
inline constexpr Rgb grey{120, 120, 120};

struct Series {
    enum class Style { line, markers };
    // A marker series' shape: shapes as well as colours tell series apart
    // for a colour-blind reader.
    enum class Shape { disc = 1, square, diamond, triangle_up, triangle_down };
    std::string label;            // empty: not in the legend
    std::vector<double> x, y;
    Style style = Style::line;
    Rgb colour = black;
    float size = 2.0f;            // line width or marker diameter, pixels
    float opacity = 1.0f;
    std::vector<std::string> point_labels;   // optional: a small label beside each point (empty: none)
    Shape shape = Shape::disc;
};

Series line(std::string label, std::vector<double> x, std::vector<double> y, Rgb colour,
            float width = 2.0f);
Series markers(std::string label, std::vector<double> x, std::vector<double> y, Rgb colour,
               float diameter = 5.0f);

struct Axis {
    std::string label;
    std::optional<double> min, max;   // unset: from the data, with a margin
    bool log = false;                 // logarithmic: ticks at powers of ten (positive data only)
};

// best: the corner whose legend box covers the fewest data points.
enum class Corner { top_left, top_right, bottom_left, bottom_right, best };

// A field on a regular grid, drawn in the viridis colour map with a colour
// bar: values[row * nx + col], row 0 at y_min.
struct Heatmap {
    int nx = 0, ny = 0;
    std::vector<double> values;
    double x_min = 0, x_max = 1, y_min = 0, y_max = 1;
    std::string label;             // the colour bar's
};

// Viridis, from dark blue (0) through green to yellow (1).
Rgb viridis(double u);

struct Panel {
    std::string title;
    Axis x, y;
    std::vector<Series> series;
    Corner legend = Corner::top_right;
    // With Corner::best: where every corner would hide data, raise the top of
    // the y axis to leave the legend a clear band.
    bool legend_room = false;
    std::optional<Heatmap> heatmap;   // drawn under the series, fills the plot area

    Panel& add(Series s) { series.push_back(std::move(s)); return *this; }
    // A log y axis where every value of every series is positive and they
    // span more than `ratio` times (a low state that would vanish on a
    // linear axis), a linear one otherwise.
    void log_y_if_wide(double ratio = 100.0);
};

struct Figure {
    Figure(int width_px = 1200, int height_px = 800, int panel_columns = 1)
        : width(width_px), height(height_px), columns(panel_columns) {}

    int width;
    int height;
    int columns;                  // panels fill rows of this many
    std::string title;            // over all panels; may be empty
    PngText metadata;             // stored as PNG text chunks
    std::deque<Panel> panels;     // a deque: add_panel's references stay valid

    Panel& add_panel(std::string title, std::string x_label, std::string y_label);
};

// Ticks on the nice-number rule (steps of 1, 2 or 5 times a power of ten)
// inside [lo, hi], about `target` of them.
std::vector<double> nice_ticks(double lo, double hi, int target = 6);
// The label of a tick value with the decimals that the step needs.
std::string tick_label(double value, double step);
// Ticks and labels of a logarithmic axis on [lo, hi] (lo > 0): the powers of
// ten, and 2 and 5 times them when the range spans less than two decades.
std::vector<double> log_ticks(double lo, double hi);
std::string log_tick_label(double value);

Image render(const Figure& figure);
// Renders the figure into a PNG file, with its metadata and the renderer
// (Canvas::renderer) as text chunks.
void save_png(const Figure& figure, const std::filesystem::path& path);

}  // namespace plot
