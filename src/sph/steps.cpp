#include "sph/steps.hpp"

#include "sph/density.hpp"
#include "sph/eos.hpp"
#include "sph/forces.hpp"
#include "sph/leapfrog.hpp"
#include "sph/parallel.hpp"
#include "sph/smoothing_length.hpp"
#include "sph/viscosity_switch.hpp"

namespace sph {

namespace {

// The solver's loops: the sums of sph/density.cpp, sph/smoothing_length.cpp
// and sph/forces.cpp over the neighbour search's band, and the updates as
// whole-array operations, piece by piece on the model's threads.
struct FastSteps final : Steps {
    void summation_density(Particles& p, const Model& model, Pairs& pairs) const override {
        sph::summation_density(p, model, pairs);
    }
    SmoothingStats solve_smoothing_lengths(Particles& p, const Model& model, Pairs& pairs) const override {
        return sph::solve_smoothing_lengths(p, model, pairs);
    }
    void equation_of_state(Particles& p, const Model& model) const override {
        p.P.resize(p.size());   // no allocation once sized
        p.c_s.resize(p.size());
        if (model.pressure_energy())   // lesson 11: P summed already
            for_each_piece(0, p.size(), model.threads, [&](Index b, Index e) { apply_pressure_energy_state(p, model.gamma, b, e); });
        else
            for_each_piece(0, p.size(), model.threads, [&](Index b, Index e) { apply_equation_of_state(p, model.gamma, b, e); });
    }
    void forces(Particles& p, const Model& model, Pairs& pairs, const Array& v_n) const override {
        compute_forces(p, model, pairs, v_n);
    }
    void viscosity_switch(Particles& p, const Model& model, double dt) const override {
        update_viscosity_switch(p, model, dt);
    }
    double time_step(const Particles& p, const Model& model, double dt_old) const override {
        return worksheet_time_step(p, model.cfl, dt_old, model.threads);
    }
    void symplectic_euler(Particles& p, const Model&, double dt, const Sums& sums) const override {
        sums.forces(p, p.v);
        const Index f = p.first, n = p.real_count();
        p.v.segment(f, n) += dt * p.a.segment(f, n);
        p.x.segment(f, n) += dt * p.v.segment(f, n);
        p.eps.segment(f, n) += dt * p.deps.segment(f, n);   // (11)
        sums.density(p);
    }
    void leapfrog(Particles& p, const Model& model, double dt, const Sums& sums) const override {
        p.v_n.resize(p.size());   // no allocation once sized
        for_each_piece(0, p.size(), model.threads, [&](Index b, Index e) {
            p.v_n.segment(b, e - b) = p.v.segment(b, e - b) + 0.5 * dt * p.a.segment(b, e - b);   // (9)
        });
        sums.forces(p, p.v_n);   // (8), (12)
        for_each_piece(p.first, p.last, model.threads, [&](Index b, Index e) {   // the real particles
            const Index n = e - b;
            p.v.segment(b, n) += dt * p.a.segment(b, n);         // (7)
            p.eps.segment(b, n) += dt * p.deps.segment(b, n);    // (11)
            p.x.segment(b, n) += dt * p.v.segment(b, n);         // (13)
        });
        sums.density(p);
    }
};

}  // namespace

const Steps& fast_steps() {
    static const FastSteps steps;
    return steps;
}

}  // namespace sph
