#include "plot/figure.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "plot/canvas.hpp"

namespace plot {
namespace {

// Text sizes in pixels: read comfortably at 100 % zoom on a 1200-pixel figure.
constexpr int tick_size = 17;
constexpr int label_size = 20;
constexpr int title_size = 21;
constexpr int figure_title_size = 23;
constexpr int legend_size = 17;
constexpr int point_label_size = 14;
constexpr int tick_length = 6;

constexpr Rgb text_colour{30, 30, 30};
constexpr Rgba frame_colour{0.25f, 0.25f, 0.25f, 1.0f};
constexpr Rgba grid_colour{0.90f, 0.90f, 0.90f, 1.0f};

Rgba rgba(Rgb c, float a = 1.0f) { return {c.r / 255.0f, c.g / 255.0f, c.b / 255.0f, a}; }

Font& font() {
    static Font f;
    return f;
}

struct Range { double lo, hi; };

double transform(double v, bool log) { return log ? (v > 0.0 ? std::log10(v) : NAN) : v; }

Range data_range(const Panel& p, bool along_x, bool log) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& s : p.series)
        for (double v : along_x ? s.x : s.y)
            if (const double t = transform(v, log); std::isfinite(t)) { lo = std::min(lo, t); hi = std::max(hi, t); }
    if (!(lo <= hi)) return {0.0, 1.0};
    if (hi - lo < 1e-12 * std::max(1.0, std::abs(hi))) {
        const double d = std::max(0.1 * std::abs(hi), 0.5);
        return {lo - d, hi + d};
    }
    // A margin of 4 % keeps markers at the extremes clear of the frame.
    const double m = 0.04 * (hi - lo);
    return {lo - m, hi + m};
}

// An axis's range, in transformed units (log10 for a log axis).
Range axis_range(const Panel& p, const Axis& a, bool along_x) {
    Range r = data_range(p, along_x, a.log);
    if (p.heatmap) r = along_x ? Range{p.heatmap->x_min, p.heatmap->x_max} : Range{p.heatmap->y_min, p.heatmap->y_max};
    if (a.min) r.lo = transform(*a.min, a.log);
    if (a.max) r.hi = transform(*a.max, a.log);
    return r;
}

// One panel laid out in pixels.
struct Layout {
    Rect plot;
    Range xr, yr;
    bool xlog = false, ylog = false;
    std::vector<double> xt, yt;   // tick values (data units)
    double px(double x) const { return plot.x0 + (transform(x, xlog) - xr.lo) / (xr.hi - xr.lo) * (plot.x1 - plot.x0); }
    double py(double y) const { return plot.y1 - (transform(y, ylog) - yr.lo) / (yr.hi - yr.lo) * (plot.y1 - plot.y0); }
};

double tick_step(const std::vector<double>& t) { return t.size() > 1 ? t[1] - t[0] : 1.0; }

std::string label_of(double v, const std::vector<double>& ticks, bool log) {
    return log ? log_tick_label(v) : tick_label(v, tick_step(ticks));
}

struct LegendBox { Rect box; int row_h; };
LegendBox legend_box(const Panel& p, const Layout& L);
std::size_t hidden_by(const Panel& p, const Layout& L, const Rect& b);

Layout lay_out(const Panel& p, Rect cell) {
    Layout L;
    L.xr = axis_range(p, p.x, true);
    L.yr = axis_range(p, p.y, false);
    L.xlog = p.x.log;
    L.ylog = p.y.log;
    L.xt = L.xlog ? log_ticks(std::pow(10.0, L.xr.lo), std::pow(10.0, L.xr.hi)) : nice_ticks(L.xr.lo, L.xr.hi, 7);
    L.yt = L.ylog ? log_ticks(std::pow(10.0, L.yr.lo), std::pow(10.0, L.yr.hi)) : nice_ticks(L.yr.lo, L.yr.hi, 6);
    int widest = 0;
    for (double v : L.yt) widest = std::max(widest, font().render(label_of(v, L.yt, L.ylog), tick_size).width);
    const int text_h = font().render("0", tick_size).height;
    const int label_h = font().render("x", label_size).height;
    const int title_h = p.title.empty() ? 0 : font().render(p.title, title_size, true).height;
    L.plot.x0 = cell.x0 + 14 + label_h + 10 + widest + tick_length + 4;
    L.plot.x1 = cell.x1 - (p.heatmap ? 150 : 28);   // room for the colour bar
    L.plot.y0 = cell.y0 + 12 + title_h + 10;
    L.plot.y1 = cell.y1 - 12 - label_h - 6 - text_h - tick_length - 4;
    // Where every corner's legend would hide data, raise the top of the y
    // axis (in log units on a log axis) by the legend's height (and its inset), so that a top corner is
    // clear; then the ticks again.
    if (p.legend_room && p.legend == Corner::best && !p.y.max && !p.heatmap) {
        const LegendBox lb = legend_box(p, L);
        if (lb.row_h > 0 && hidden_by(p, L, lb.box) > 0) {
            const double plot_h = L.plot.y1 - L.plot.y0, band = (lb.box.y1 - lb.box.y0) + 2 * 12 + 8;
            if (band < 0.6 * plot_h) {
                L.yr.hi = L.yr.lo + (L.yr.hi - L.yr.lo) * plot_h / (plot_h - band);
                L.yt = L.ylog ? log_ticks(std::pow(10.0, L.yr.lo), std::pow(10.0, L.yr.hi)) : nice_ticks(L.yr.lo, L.yr.hi, 6);
            }
        }
    }
    return L;
}

std::vector<float> to_pixels(const Layout& L, const std::vector<double>& x, const std::vector<double>& y,
                             std::size_t begin, std::size_t end) {
    std::vector<float> xy;
    xy.reserve(2 * (end - begin));
    for (std::size_t k = begin; k < end; ++k) {
        xy.push_back(float(L.px(x[k])));
        xy.push_back(float(L.py(y[k])));
    }
    return xy;
}

// How many data points (and line samples) the box would hide.
std::size_t hidden_by(const Panel& p, const Layout& L, const Rect& b) {
    std::size_t hidden = 0;
    for (const auto& s : p.series)
        for (std::size_t k = 0; k < s.x.size(); ++k) {
            const double px = L.px(s.x[k]), py = L.py(s.y[k]);
            if (px >= b.x0 - 4 && px < b.x1 + 4 && py >= b.y0 - 4 && py < b.y1 + 4) ++hidden;
        }
    return hidden;
}

LegendBox legend_box(const Panel& p, const Layout& L) {
    int widest = 0, rows = 0;
    for (const auto& s : p.series)
        if (!s.label.empty()) { widest = std::max(widest, font().render(s.label, legend_size).width); ++rows; }
    const int row_h = legend_size + 9, pad = 9, sample = 34;
    const int w = pad + sample + 8 + widest + pad, h = pad + rows * row_h + pad - 6;
    const int inset = 12;
    auto box_at = [&](Corner c) {
        const bool left = c == Corner::top_left || c == Corner::bottom_left;
        const bool top = c == Corner::top_left || c == Corner::top_right;
        const int x0 = left ? L.plot.x0 + inset : L.plot.x1 - inset - w;
        const int y0 = top ? L.plot.y0 + inset : L.plot.y1 - inset - h;
        return Rect{x0, y0, x0 + w, y0 + h};
    };
    Corner corner = p.legend;
    if (corner == Corner::best) {
        // Count the data points (and line samples) each candidate box would hide.
        std::size_t fewest = std::numeric_limits<std::size_t>::max();
        for (Corner c : {Corner::top_right, Corner::top_left, Corner::bottom_right, Corner::bottom_left}) {
            const std::size_t hidden = hidden_by(p, L, box_at(c));
            if (hidden < fewest) { fewest = hidden; corner = c; }
        }
    }
    return {box_at(corner), rows ? row_h : 0};
}

void draw_panel_gl(Canvas& c, const Panel& p, const Layout& L) {
    const Rect& r = L.plot;
    // Grid at the ticks, under everything else; one-pixel rectangles stay crisp.
    for (double t : L.xt) {
        const int x = int(std::floor(L.px(t)));
        c.fill_rect({x, r.y0, x + 1, r.y1}, grid_colour);
    }
    for (double t : L.yt) {
        const int y = int(std::floor(L.py(t)));
        c.fill_rect({r.x0, y, r.x1, y + 1}, grid_colour);
    }
    for (const auto& s : p.series) {
        const Rgba colour = rgba(s.colour, s.opacity);
        if (s.style == Series::Style::markers) {
            c.markers(to_pixels(L, s.x, s.y, 0, s.x.size()), s.size, colour, r, int(s.shape));
            continue;
        }
        // A line breaks where a value is not finite.
        std::size_t begin = 0;
        for (std::size_t k = 0; k <= s.x.size(); ++k) {
            if (k == s.x.size() || !std::isfinite(s.x[k]) || !std::isfinite(s.y[k])) {
                if (k - begin >= 2) c.polyline(to_pixels(L, s.x, s.y, begin, k), s.size, colour, r);
                begin = k + 1;
            }
        }
    }
    // Frame and outward ticks.
    c.fill_rect({r.x0 - 1, r.y0 - 1, r.x1 + 1, r.y0}, frame_colour);
    c.fill_rect({r.x0 - 1, r.y1, r.x1 + 1, r.y1 + 1}, frame_colour);
    c.fill_rect({r.x0 - 1, r.y0 - 1, r.x0, r.y1 + 1}, frame_colour);
    c.fill_rect({r.x1, r.y0 - 1, r.x1 + 1, r.y1 + 1}, frame_colour);
    for (double t : L.xt) {
        const int x = int(std::floor(L.px(t)));
        c.fill_rect({x, r.y1 + 1, x + 1, r.y1 + 1 + tick_length}, frame_colour);
    }
    for (double t : L.yt) {
        const int y = int(std::floor(L.py(t)));
        c.fill_rect({r.x0 - 1 - tick_length, y, r.x0 - 1, y + 1}, frame_colour);
    }
    // Legend: a light box over the data, one sample per labelled series.
    const LegendBox lb = legend_box(p, L);
    if (lb.row_h == 0) return;
    const Rect& b = lb.box;
    c.fill_rect(b, {1.0f, 1.0f, 1.0f, 0.92f});
    const Rgba edge{0.75f, 0.75f, 0.75f, 1.0f};
    c.fill_rect({b.x0, b.y0, b.x1, b.y0 + 1}, edge);
    c.fill_rect({b.x0, b.y1 - 1, b.x1, b.y1}, edge);
    c.fill_rect({b.x0, b.y0, b.x0 + 1, b.y1}, edge);
    c.fill_rect({b.x1 - 1, b.y0, b.x1, b.y1}, edge);
    int row = 0;
    for (const auto& s : p.series) {
        if (s.label.empty()) continue;
        const float y = float(b.y0 + 9 + row * lb.row_h + legend_size / 2 + 2);
        const float x0 = float(b.x0 + 9), x1 = x0 + 34.0f;
        const Rgba colour = rgba(s.colour, s.opacity);
        if (s.style == Series::Style::markers) {
            // Larger than on the plot, so that a tiny particle marker still reads.
            c.markers({(x0 + x1) / 2, y}, std::max(s.size, 8.0f), colour, b, int(s.shape));
        } else {
            c.polyline({x0, y, x1, y}, s.size, colour, b);
        }
        ++row;
    }
}

std::pair<double, double> value_range(const Heatmap& h) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (double v : h.values)
        if (std::isfinite(v)) { lo = std::min(lo, v); hi = std::max(hi, v); }
    if (!(lo < hi)) { lo -= 0.5; hi += 0.5; }
    return {lo, hi};
}

void fill(Image& image, int x0, int y0, int x1, int y1, Rgb c) {
    for (int y = std::max(0, y0); y < std::min(image.height, y1); ++y)
        for (int x = std::max(0, x0); x < std::min(image.width, x1); ++x) {
            std::uint8_t* d = image.at(x, y);
            d[0] = c.r; d[1] = c.g; d[2] = c.b;
        }
}

// The field, pixel by pixel (nearest cell), and a colour bar right of the plot.
void draw_heatmap(Image& image, const Heatmap& h, const Layout& L) {
    const Rect& r = L.plot;
    const auto [lo, hi] = value_range(h);
    for (int y = r.y0; y < r.y1; ++y) {
        const double fy = (r.y1 - 0.5 - y) / (r.y1 - r.y0);          // 0 at the bottom
        const int row = std::clamp(int(fy * h.ny), 0, h.ny - 1);
        for (int x = r.x0; x < r.x1; ++x) {
            const double fx = (x + 0.5 - r.x0) / (r.x1 - r.x0);
            const int col = std::clamp(int(fx * h.nx), 0, h.nx - 1);
            const double v = h.values[std::size_t(row) * h.nx + col];
            const Rgb c = std::isfinite(v) ? viridis((v - lo) / (hi - lo)) : Rgb{255, 255, 255};
            fill(image, x, y, x + 1, y + 1, c);
        }
    }
    const int bx0 = r.x1 + 22, bx1 = bx0 + 22;
    for (int y = r.y0; y < r.y1; ++y) fill(image, bx0, y, bx1, y + 1, viridis(double(r.y1 - 1 - y) / (r.y1 - r.y0 - 1)));
    const Rgb edge{64, 64, 64};
    fill(image, bx0 - 1, r.y0 - 1, bx1 + 1, r.y0, edge);
    fill(image, bx0 - 1, r.y1, bx1 + 1, r.y1 + 1, edge);
    fill(image, bx0 - 1, r.y0, bx0, r.y1, edge);
    fill(image, bx1, r.y0, bx1 + 1, r.y1, edge);
    const auto ticks = nice_ticks(lo, hi, 6);
    int widest = 0;
    for (double t : ticks) {
        const int y = int(std::lround(r.y1 - 1 - (t - lo) / (hi - lo) * (r.y1 - r.y0 - 1)));
        fill(image, bx1 + 1, y, bx1 + 1 + tick_length, y + 1, edge);
        const auto label = font().render(tick_label(t, tick_step(ticks)), tick_size);
        widest = std::max(widest, label.width);
        draw_text(image, label, bx1 + tick_length + 4, y + 1, Align::start, Align::centre, text_colour);
    }
    draw_text(image, font().render(h.label, label_size), bx1 + tick_length + 10 + widest, (r.y0 + r.y1) / 2,
              Align::start, Align::centre, text_colour, true);
}

void draw_panel_text(Image& image, const Panel& p, const Layout& L) {
    const Rect& r = L.plot;
    for (double t : L.xt)
        draw_text(image, font().render(label_of(t, L.xt, L.xlog), tick_size), int(std::floor(L.px(t))) + 1,
                  r.y1 + tick_length + 4, Align::centre, Align::start, text_colour);
    for (double t : L.yt)
        draw_text(image, font().render(label_of(t, L.yt, L.ylog), tick_size), r.x0 - tick_length - 5,
                  int(std::floor(L.py(t))) + 1, Align::end, Align::centre, text_colour);
    const auto xl = font().render(p.x.label, label_size);
    draw_text(image, xl, (r.x0 + r.x1) / 2, r.y1 + tick_length + 4 + font().render("0", tick_size).height + 6,
              Align::centre, Align::start, text_colour);
    int widest = 0;
    for (double t : L.yt) widest = std::max(widest, font().render(label_of(t, L.yt, L.ylog), tick_size).width);
    const auto yl = font().render(p.y.label, label_size);
    draw_text(image, yl, r.x0 - tick_length - 5 - widest - 10, (r.y0 + r.y1) / 2, Align::end, Align::centre,
              text_colour, true);
    if (!p.title.empty())
        draw_text(image, font().render(p.title, title_size, true), (r.x0 + r.x1) / 2, r.y0 - 10, Align::centre,
                  Align::end, text_colour);
    // Point labels go to whichever corner of their point (above right, below
    // left, above left, below right) covers the least of the data and of the
    // labels placed before them. A marker counts as much as a whole line
    // segment, and as covered when the label touches any of it: a label may
    // cross a line, but should not hide a point.
    struct Ink { double x, y, reach; long weight; };
    std::vector<Ink> ink;   // pixel positions of the data, lines sampled finely
    for (const auto& s : p.series)
        for (std::size_t k = 0; k < s.x.size(); ++k) {
            const bool marker = s.style == Series::Style::markers;
            ink.push_back({L.px(s.x[k]), L.py(s.y[k]), marker ? 2.0 + 0.5 * s.size : 2.0, marker ? 16 : 1});
            if (!marker && k + 1 < s.x.size())
                for (int f = 1; f < 16; ++f) {
                    const double u = f / 16.0;
                    ink.push_back({(1 - u) * L.px(s.x[k]) + u * L.px(s.x[k + 1]),
                                   (1 - u) * L.py(s.y[k]) + u * L.py(s.y[k + 1]), 2.0, 1});
                }
        }
    std::vector<Rect> placed;
    for (const auto& s : p.series)
        for (std::size_t k = 0; k < s.point_labels.size() && k < s.x.size(); ++k) {
            if (s.point_labels[k].empty()) continue;
            const TextBitmap text = font().render(s.point_labels[k], point_label_size);
            const int x = int(L.px(s.x[k])), y = int(L.py(s.y[k]));
            Rect best{};
            long fewest = -1;
            for (const auto& [dx, dy] : {std::pair{1, -1}, std::pair{-1, 1}, std::pair{-1, -1}, std::pair{1, 1}}) {
                const int x0 = dx > 0 ? x + 7 : x - 7 - text.width, y0 = dy < 0 ? y - 5 - text.height : y + 5;
                const Rect r{x0, y0, x0 + text.width, y0 + text.height};
                long cover = 0;
                for (const Ink& i : ink)
                    cover += i.weight * (i.x >= r.x0 - i.reach && i.x < r.x1 + i.reach && i.y >= r.y0 - i.reach &&
                                         i.y < r.y1 + i.reach);
                for (const Rect& q : placed) cover += 1000 * (r.x0 < q.x1 && q.x0 < r.x1 && r.y0 < q.y1 && q.y0 < r.y1);
                // never outside the panel's frame (into a neighbouring panel, or off the image)
                if (r.x0 < L.plot.x0 || r.x1 > L.plot.x1 || r.y0 < L.plot.y0 || r.y1 > L.plot.y1) cover += 100000;
                if (fewest < 0 || cover < fewest) { fewest = cover; best = r; }
            }
            placed.push_back(best);
            draw_text(image, text, best.x0, best.y0, Align::start, Align::start, text_colour);
        }
    const LegendBox lb = legend_box(p, L);
    int row = 0;
    for (const auto& s : p.series) {
        if (s.label.empty()) continue;
        const int y = lb.box.y0 + 9 + row * lb.row_h + legend_size / 2 + 2;
        draw_text(image, font().render(s.label, legend_size), lb.box.x0 + 9 + 34 + 8, y, Align::start,
                  Align::centre, text_colour);
        ++row;
    }
}

}  // namespace

Rgb viridis(double u) {
    // Nine samples of the viridis map, linearly interpolated.
    static const Rgb anchors[] = {{68, 1, 84},    {71, 44, 122},  {59, 81, 139},   {44, 113, 142}, {33, 145, 140},
                                  {39, 173, 129}, {92, 200, 99},  {170, 220, 50},  {253, 231, 37}};
    u = std::clamp(std::isfinite(u) ? u : 0.0, 0.0, 1.0) * 8.0;
    const int k = std::min(int(u), 7);
    const double f = u - k;
    auto mix = [f](std::uint8_t a, std::uint8_t b) { return std::uint8_t(std::lround(a + (b - a) * f)); };
    return {mix(anchors[k].r, anchors[k + 1].r), mix(anchors[k].g, anchors[k + 1].g), mix(anchors[k].b, anchors[k + 1].b)};
}

Series line(std::string label, std::vector<double> x, std::vector<double> y, Rgb colour, float width) {
    return {std::move(label), std::move(x), std::move(y), Series::Style::line, colour, width, 1.0f, {}, Series::Shape::disc};
}

Series markers(std::string label, std::vector<double> x, std::vector<double> y, Rgb colour, float diameter) {
    return {std::move(label), std::move(x), std::move(y), Series::Style::markers, colour, diameter, 1.0f, {}, Series::Shape::disc};
}

void Panel::log_y_if_wide(double ratio) {
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (const auto& s : series)
        for (double v : s.y) lo = std::min(lo, v), hi = std::max(hi, v);
    y.log = lo > 0.0 && hi > ratio * lo;
}

Panel& Figure::add_panel(std::string title, std::string x_label, std::string y_label) {
    Panel p;
    p.title = std::move(title);
    p.x.label = std::move(x_label);
    p.y.label = std::move(y_label);
    panels.push_back(std::move(p));
    return panels.back();
}

std::vector<double> nice_ticks(double lo, double hi, int target) {
    // Heckbert's nice numbers ("Nice numbers for graph labels", Graphics Gems,
    // 1990), applied to the step directly so that short ranges get enough ticks.
    auto nice = [](double x) {
        const double e = std::floor(std::log10(x));
        const double f = x / std::pow(10.0, e);
        const double n = f < 1.5 ? 1 : f < 3 ? 2 : f < 7 ? 5 : 10;
        return n * std::pow(10.0, e);
    };
    std::vector<double> ticks;
    if (!(hi > lo) || target < 2) return ticks;
    const double step = nice((hi - lo) / (target - 1));
    // Tick k is k * step; for steps below one it is k / (1 / step), which is
    // the nearest double to the decimal (0.6, not 0.6000000000000001).
    const double inverse = step < 1.0 ? std::round(1.0 / step) : 0.0;
    for (double k = std::ceil(lo / step - 1e-9); k <= std::floor(hi / step + 1e-9); k += 1.0)
        ticks.push_back(k == 0.0 ? 0.0 : inverse > 0.0 ? k / inverse : k * step);
    return ticks;
}

std::vector<double> log_ticks(double lo, double hi) {
    std::vector<double> ticks;
    if (!(lo > 0.0 && hi > lo)) return ticks;
    const int e0 = int(std::floor(std::log10(lo))), e1 = int(std::ceil(std::log10(hi)));
    auto within = [&](double v) { return v >= lo * (1 - 1e-9) && v <= hi * (1 + 1e-9); };
    int decades = 0;
    for (int e = e0; e <= e1; ++e) decades += within(std::pow(10.0, e));
    // Fewer than three powers of ten in view: 2 and 5 times them too.
    const std::vector<double> mantissas = decades < 3 ? std::vector<double>{1, 2, 5} : std::vector<double>{1};
    for (int e = e0; e <= e1; ++e)
        for (double m : mantissas)
            if (within(m * std::pow(10.0, e))) ticks.push_back(m * std::pow(10.0, e));
    return ticks;
}

std::string log_tick_label(double value) {
    static const char* digits[] = {"⁰", "¹", "²", "³", "⁴", "⁵", "⁶", "⁷", "⁸", "⁹"};
    const int e = int(std::floor(std::log10(value) + 1e-9));
    const long mantissa = std::lround(value / std::pow(10.0, e));
    if (e >= 0 && e <= 3) return std::to_string(std::lround(value));   // 1, 20, 500, 1000
    std::string power = e < 0 ? "10⁻" : "10";
    for (char c : std::to_string(std::abs(e))) power += digits[c - '0'];
    return mantissa == 1 ? power : std::to_string(mantissa) + "·" + power;
}

std::string tick_label(double value, double step) {
    const int decimals = std::max(0, -int(std::floor(std::log10(step) + 1e-9)));
    char buf[64];
    std::snprintf(buf, sizeof buf, "%.*f", decimals, value);
    std::string s = buf;
    if (s.find_first_not_of("-0.") == std::string::npos) return std::string(1, '0');  // never "-0.0"
    return s;
}

Image render(const Figure& figure) {
    Canvas& c = Canvas::get();
    c.begin(figure.width, figure.height, {1.0f, 1.0f, 1.0f, 1.0f});
    const int columns = std::max(1, figure.columns);
    const int rows = (int(figure.panels.size()) + columns - 1) / columns;
    const int top = figure.title.empty() ? 0 : font().render(figure.title, figure_title_size, true).height + 16;
    std::vector<Layout> layouts;
    for (std::size_t k = 0; k < figure.panels.size(); ++k) {
        const int col = int(k) % columns, row = int(k) / columns;
        const int cw = figure.width / columns, ch = (figure.height - top) / std::max(rows, 1);
        const Rect cell{col * cw, top + row * ch, (col + 1) * cw, top + (row + 1) * ch};
        layouts.push_back(lay_out(figure.panels[k], cell));
        draw_panel_gl(c, figure.panels[k], layouts.back());
    }
    Image image = c.finish();
    if (!figure.title.empty())
        draw_text(image, font().render(figure.title, figure_title_size, true), figure.width / 2, 12,
                  Align::centre, Align::start, text_colour);
    for (std::size_t k = 0; k < figure.panels.size(); ++k) {
        if (figure.panels[k].heatmap) draw_heatmap(image, *figure.panels[k].heatmap, layouts[k]);
        draw_panel_text(image, figure.panels[k], layouts[k]);
    }
    return image;
}

void save_png(const Figure& figure, const std::filesystem::path& path) {
    const Image image = render(figure);
    PngText text = figure.metadata;
    text["Renderer"] = Canvas::get().renderer();
    write_png(path, image, text);
}

}  // namespace plot
