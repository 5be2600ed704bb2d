// The four-panel figure of a run's state (panels.hpp).
#include "panels.hpp"

#include "course/figures.hpp"
#include "io/text.hpp"
#include "plot/figure.hpp"

namespace fs = std::filesystem;

namespace sph_cli {

void four_panels(const sph::Scene& sc, const sph::Run& run, const sph::ExactRiemann* exact, const fs::path& png,
                 const std::string& note, const Reference* ref) {
    plot::Figure fig(1400, 1100, 2);
    fig.title = sph::printf_string("%s at t = %.4g%s", sc.name.c_str(), run.t, note.c_str());
    fig.metadata = {{"Scene", sc.name}, {"Source", sc.source},
                    {"Parameters", "n=" + std::to_string(sc.n) + " alpha=" + std::to_string(sc.model.viscosity.alpha) +
                                       " beta=" + std::to_string(sc.model.viscosity.beta) + " cfl=" +
                                       std::to_string(sc.model.cfl) + " h/dx=" + std::to_string(sc.model.h_over_dx)}};
    const sph::Quantity qs[] = {sph::Quantity::rho, sph::Quantity::v, sph::Quantity::P, sph::Quantity::eps};
    const char* names[] = {"Density", "Velocity", "Pressure", "Specific internal energy"};
    // The gas's extent now (with fixed boundaries the ends move with the gas).
    const double lo = run.p.x[run.p.first], hi = run.p.x[run.p.last - 1];
    for (int k = 0; k < 4; ++k) {
        auto& panel = sph::add_solution_panel(fig, names[k], qs[k], run.p, run.v, exact, run.t, lo, hi);
        panel.series.back().size = run.p.real_count() > 2000 ? 3.0f : 4.0f;
        if (ref && ref->values.count(qs[k]))   // under the particles
            panel.series.insert(panel.series.begin(),
                                plot::line(ref->label, ref->x, ref->values.at(qs[k]), plot::orange, 4.0f));   // wider than a marker: it shows beside them
        else if (!exact) panel.series.back().label.clear();   // one kind of data: no legend needed
        panel.legend = plot::Corner::best;
        panel.log_y_if_wide();   // LeBlanc's rho = 1e-3, the strong shock's P = 0.01
        panel.legend_room = true;
    }
    if (ref) fig.metadata["Reference"] = ref->label;
    plot::save_png(fig, png);
}

}  // namespace sph_cli
