#include "course/figures.hpp"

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
