#include "course/figures.hpp"

#include <algorithm>
#include <limits>

#include "io/text.hpp"
#include "plot/canvas.hpp"

namespace sph {
namespace {

double pick(const ExactSample& s, Quantity q) {
    switch (q) {
        case Quantity::rho: return s.rho;
        case Quantity::v: return s.u;
        case Quantity::P: return s.p;
        case Quantity::eps: return s.eps;
    }
    return 0.0;
}

const char* axis_name(Quantity q) {
    switch (q) {
        case Quantity::rho: return "ρ";
        case Quantity::v: return "v";
        case Quantity::P: return "P";
        case Quantity::eps: return "ε";
    }
    return "";
}

std::vector<double> real(const Array& a, const Particles& p) {
    return std::vector<double>(a.data() + p.first, a.data() + p.last);
}

}  // namespace

plot::Panel& add_solution_panel(plot::Figure& fig, const std::string& title, Quantity q, const Particles& p,
                                const Array& v, const ExactRiemann& exact, double t, double x_lo, double x_hi,
                                const std::string& particle_label, plot::Rgb colour) {
    return add_solution_panel(fig, title, q, p, v, &exact, t, x_lo, x_hi, particle_label, colour);
}

plot::Panel& add_solution_panel(plot::Figure& fig, const std::string& title, Quantity q, const Particles& p,
                                const Array& v, const ExactRiemann* exact, double t, double x_lo, double x_hi,
                                const std::string& particle_label, plot::Rgb colour) {
    auto& panel = fig.add_panel(title, "x", axis_name(q));
    if (exact) {
        std::vector<double> xs, ys;
        constexpr int samples = 4001;   // fine enough that the jumps look vertical
        for (int k = 0; k < samples; ++k) {
            xs.push_back(x_lo + (x_hi - x_lo) * k / (samples - 1));
            ys.push_back(pick(exact->sample(xs.back(), t), q));
        }
        panel.add(plot::line("exact", xs, ys, plot::black, 2.0f));
    }
    add_particles(panel, q, p, v, particle_label, colour);
    panel.x.min = x_lo;
    panel.x.max = x_hi;
    return panel;
}

void add_particles(plot::Panel& panel, Quantity q, const Particles& p, const Array& v, const std::string& label,
                   plot::Rgb colour, float diameter) {
    const Array& values = q == Quantity::rho ? p.rho : q == Quantity::v ? v : q == Quantity::P ? p.P : p.eps;
    panel.add(plot::markers(label, real(p.x, p), real(values, p), colour, diameter));
}

void write_snapshot_csv(const std::filesystem::path& path, const Particles& p, const Array& v,
                        const ExactRiemann& exact, double t) {
    write_snapshot_csv(path, p, v, &exact, t);
}

void write_snapshot_csv(const std::filesystem::path& path, const Particles& p, const Array& v,
                        const ExactRiemann* exact, double t) {
    std::vector<Column> columns = {{"x", real(p.x, p)}, {"rho", real(p.rho, p)}, {"v", real(v, p)},
                                   {"eps", real(p.eps, p)}, {"P", real(p.P, p)}, {"h", real(p.h, p)},
                                   {"m", real(p.m, p)}};
    if (exact) {
        std::vector<double> rho_e, v_e, P_e, eps_e;
        for (Index i = p.first; i < p.last; ++i) {
            const ExactSample s = exact->sample(p.x[i], t);
            rho_e.push_back(s.rho);
            v_e.push_back(s.u);
            P_e.push_back(s.p);
            eps_e.push_back(s.eps);
        }
        columns.insert(columns.end(), {{"rho_exact", rho_e}, {"v_exact", v_e}, {"P_exact", P_e}, {"eps_exact", eps_e}});
    }
    write_csv(path, columns);
}

}  // namespace sph

namespace sph {

DensityFilm::DensityFilm(std::string name, double t_end, int frames, const ExactRiemann* exact)
    : name_(std::move(name)), t_end_(t_end), frames_(frames), exact_(exact) {}

void DensityFilm::record(const Particles& p, double t) {
    const double slack = 1e-12 * t_end_;   // a step that lands on a frame's time by rounding
    const auto frame_time = [&](int k) { return t_end_ * k / frames_; };
    if (next_ > frames_ || t < frame_time(next_) - slack) return;
    shots_.push_back({t, real(p.x, p), real(p.rho, p)});
    // A step longer than the time between frames passes over some: they are skipped.
    while (next_ <= frames_ && frame_time(next_) <= t + slack) ++next_;
}

void DensityFilm::save(const std::filesystem::path& path, const plot::PngText& metadata, int frame_ms) const {
    // Axes that every frame shares: the gas's widest extent, and every
    // density shown (the exact one's too).
    double x_lo = std::numeric_limits<double>::infinity(), x_hi = -x_lo;
    for (const Shot& s : shots_) {
        x_lo = std::min(x_lo, s.x.front());
        x_hi = std::max(x_hi, s.x.back());
    }
    constexpr int samples = 1601;
    std::vector<double> xs(samples);
    for (int k = 0; k < samples; ++k) xs[std::size_t(k)] = x_lo + (x_hi - x_lo) * k / (samples - 1);
    std::vector<std::vector<double>> exact_rho(shots_.size());
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (std::size_t f = 0; f < shots_.size(); ++f) {
        for (double r : shots_[f].rho) lo = std::min(lo, r), hi = std::max(hi, r);
        if (!exact_) continue;
        for (double x : xs) exact_rho[f].push_back(exact_->sample(x, shots_[f].t).rho);
        for (double r : exact_rho[f]) lo = std::min(lo, r), hi = std::max(hi, r);
    }
    const bool log = lo > 0.0 && hi > 100.0 * lo;   // as Panel::log_y_if_wide
    const float diameter = shots_.front().x.size() > 2000 ? 2.5f : 3.5f;

    plot::Animation film;
    for (std::size_t f = 0; f < shots_.size(); ++f) {
        plot::Figure fig(960, 540);
        auto& panel = fig.add_panel(printf_string("%s: density at t = %.4g%s", name_.c_str(), shots_[f].t,
                                                  exact_ ? " (blue: SPH particles, black: exact)" : ""),
                                    "x", "ρ");
        if (exact_) panel.add(plot::line("", xs, exact_rho[f], plot::black, 2.0f));
        panel.add(plot::markers("", shots_[f].x, shots_[f].rho, plot::blue, diameter));
        panel.x.min = x_lo;
        panel.x.max = x_hi;
        panel.y.log = log;
        panel.y.min = log ? lo / 1.5 : std::min(0.0, lo);
        panel.y.max = log ? hi * 1.5 : hi + 0.08 * (hi - std::min(0.0, lo));
        film.add(plot::render(fig));
    }
    plot::PngText text = metadata;
    text["Renderer"] = plot::Canvas::get().renderer();   // as plot::save_png: who drew it
    film.save(path, frame_ms, 1500, text);
}

}  // namespace sph
