#include "course/plain_steps.hpp"

#include <stdexcept>

#include "lessons/01_kernel/kernel.hpp"
#include "lessons/02_density/density.hpp"
#include "lessons/03_pressure/pressure.hpp"
#include "lessons/04_viscosity/viscosity.hpp"
#include "lessons/05_leapfrog/leapfrog.hpp"
#include "lessons/06_adaptive_h/smoothing_length.hpp"
#include "lessons/07_conductivity/conductivity.hpp"
#include "lessons/08_viscosity_switch/viscosity_switch.hpp"
#include "lessons/09_wendland/wendland.hpp"
#include "lessons/10_godunov/godunov.hpp"
#include "lessons/11_pressure_energy/pressure_energy.hpp"
#include "lessons/12_meshless/meshless.hpp"
#include "sph/forces.hpp"
#include "sph/godunov.hpp"
#include "sph/leapfrog.hpp"
#include "sph/shock_tube.hpp"
#include "sph/viscosity.hpp"
#include "course/worksheet_runs.hpp"

namespace sph {

namespace {

// The model's kernel: lesson 01's M4 or lesson 09's Wendland C2.
struct KernelFunctions {
    plain::KernelFunction W, dW;
};
KernelFunctions kernel_of(const Model& model) {
    if (model.kernel == Kernel::wendland_c2) return {plain::W_C2, plain::dW_C2};
    return {plain::W, plain::dW};
}

// Lesson 10: each pair's Riemann problem in place of its pressures and
// viscosity (or, with sph_in_rarefactions, lesson 06's pair where it is two
// rarefactions below both pressures), with the divergence of lesson 08 (for
// a figure or a switch).
void godunov_forces(Particles& p, const Model& model, const std::vector<Pair>& pairs, const Array& v_n) {
    const plain::KernelFunction dW = kernel_of(model).dW;
    const bool own_h = model.grad_h(), second = model.godunov.order == 2;
    plain::Slopes s;
    if (second) plain::limited_slopes(p, pairs, v_n, dW, own_h, s);
    for (const auto [i, j] : pairs) {   // i < j: i is the left particle
        const double x_ij = p.x[i] - p.x[j], h_ij = 0.5 * (p.h[i] + p.h[j]);
        const double dW_i = dW(x_ij, own_h ? p.h[i] : h_ij), dW_j = own_h ? dW(x_ij, p.h[j]) : dW_i;
        const Side left{p.x[i], p.rho[i], v_n[i], p.P[i], second ? s.rho[i] : 0.0, second ? s.v[i] : 0.0, second ? s.P[i] : 0.0};
        const Side right{p.x[j], p.rho[j], v_n[j], p.P[j], second ? s.rho[j] : 0.0, second ? s.v[j] : 0.0, second ? s.P[j] : 0.0};
        const Star star = pair_star(model.godunov, model.gamma, left, right);   // P*_ij, v*_ij
        if (model.godunov.sph_in_rarefactions)
            plain::add_godunov_pair_forces_sph_in_rarefactions(p, v_n, i, j, dW_i, dW_j, star);
        else
            plain::add_godunov_pair_forces(p, v_n, i, j, dW_i, dW_j, star);
        plain::add_pair_divergence(p, i, j, v_n[i] - v_n[j], dW_i, dW_j);
    }
    plain::finish_divergence(p);
}

}  // namespace

void plain_summation_density(Particles& p, const Model& model, Pairs& pairs) {
    const std::vector<Pair>& list = pair_list(pairs, p.x, p.h);
    plain::summation_density(p, list, kernel_of(model).W);   // lesson 02 (with lesson 09's kernel)
    if (model.pressure_energy()) plain::summation_pressure(p, list, model.gamma, kernel_of(model).W);   // lesson 11
}

void plain_forces(Particles& p, const Model& model, Pairs& pairs, const Array& v_n) {
    const std::vector<Pair>& list = pair_list(pairs, p.x, p.h);
    const Index n = p.size();
    p.a.setZero(n);
    p.deps.setZero(n);
    p.div_v.setZero(n);
    if (model.godunov_sph()) {
        godunov_forces(p, model, list, v_n);
        hold_boundary_particles(p, model);
        return;
    }
    const plain::KernelFunction dW = kernel_of(model).dW;                            // lesson 01, or 09
    const bool own_h = model.grad_h();                                               // lesson 06
    const bool worksheet_form = !own_h && !model.pdv();                              // lesson 03
    const Viscosity& visc = model.viscosity;
    const bool viscous = model.viscous();                                            // lesson 04
    const double alpha_u = model.conductivity.alpha_u;                               // lesson 07
    const bool conducts = model.conducts();
    const bool switched = model.switched();                                          // lesson 08
    const bool pressure_energy = model.pressure_energy();                            // lesson 11
    const bool levelling = model.levels_pressure();
    for (const auto [i, j] : list) {
        const double x_ij = p.x[i] - p.x[j], v_ij = v_n[i] - v_n[j];
        const double h_ij = 0.5 * (p.h[i] + p.h[j]);
        // Lesson 04's viscosity; with the switch, the pair's own alpha_ij.
        double Pi_ij = 0.0;
        if (viscous)
            Pi_ij = plain::Pi_ij(switched ? switched_pair(visc, 0.5 * (p.alpha[i] + p.alpha[j])) : visc, x_ij, v_ij, h_ij,
                                 0.5 * (p.c_s[i] + p.c_s[j]), 0.5 * (p.rho[i] + p.rho[j]));
        // Each side's kernel gradient: its own h in the grad-h form, else h_ij.
        const double dW_i = dW(x_ij, own_h ? p.h[i] : h_ij), dW_j = own_h ? dW(x_ij, p.h[j]) : dW_i;
        if (pressure_energy) plain::add_pressure_energy_pair_forces(p, i, j, v_ij, dW_i, dW_j, Pi_ij, model.gamma, model.energy);   // lesson 11
        else if (worksheet_form) plain::add_pair_forces(p, v_n, i, j, Pi_ij, dW);     // (8), (12): lesson 03
        else plain::add_grad_h_pair_forces(p, i, j, v_ij, dW_i, dW_j, Pi_ij, model.energy);   // lesson 06
        if (conducts && levelling)
            plain::add_pair_levelling_conduction(p, i, j, v_ij, 0.5 * (dW_i + dW_j), alpha_u, model.gamma);   // lesson 11
        else if (conducts) plain::add_pair_conduction(p, i, j, 0.5 * (dW_i + dW_j), alpha_u);   // lesson 07
        if (switched) plain::add_pair_divergence(p, i, j, v_ij, dW_i, dW_j);            // lesson 08
    }
    if (switched) plain::finish_divergence(p);
    hold_boundary_particles(p, model);
}

namespace {

struct PlainSteps final : Steps {
    void summation_density(Particles& p, const Model& model, Pairs& pairs) const override {
        plain_summation_density(p, model, pairs);
    }
    SmoothingStats solve_smoothing_lengths(Particles& p, const Model& model, Pairs&) const override {
        const KernelFunctions k = kernel_of(model);
        if (model.pressure_energy())
            return plain::solve_pressure_smoothing_lengths(p, model.h_over_dx, model.gamma, k.W, k.dW);   // lesson 11
        return plain::solve_smoothing_lengths(p, model.h_over_dx, k.W, k.dW);   // lesson 06
    }
    void equation_of_state(Particles& p, const Model& model) const override {
        if (model.pressure_energy()) plain::pressure_energy_state(p, model.gamma);   // lesson 11: P summed already
        else plain::equation_of_state(p, model.gamma);   // (6), (5): lesson 03
    }
    void forces(Particles& p, const Model& model, Pairs& pairs, const Array& v_n) const override {
        plain_forces(p, model, pairs, v_n);
    }
    void viscosity_switch(Particles& p, const Model& model, double dt) const override {
        plain::update_viscosity_switch(p, model, dt);   // lesson 08
    }
    double time_step(const Particles& p, const Model& model, double dt_old) const override {
        return plain::time_step(p, model.cfl, dt_old);   // (4): lesson 05
    }
    void symplectic_euler(Particles& p, const Model&, double dt, const Sums& sums) const override {
        plain::symplectic_euler(p, dt, sums);   // lesson 03
    }
    void leapfrog(Particles& p, const Model&, double dt, const Sums& sums) const override {
        plain::leapfrog(p, dt, sums);   // (9), (7), (11), (13): lesson 05
    }
};

}  // namespace

const Steps& plain_steps() {
    static const PlainSteps steps;
    return steps;
}

namespace {

// Lesson 12: the meshless step's parts, one lesson function each.
struct PlainMeshless final : MeshlessSteps {
    void kernel_volumes(const Particles& p, const Model& model, Pairs& pairs, KernelGeometry& g) const override {
        plain::kernel_volumes(p, pair_list(pairs, p.x, p.h), kernel_of(model).W, g);   // (12.8)
    }
    void slopes(const Particles& p, const Model& model, MeshlessWork& w) const override {
        if (model.godunov.order != 2) {   // first order: each particle's own state at its faces
            for (Array* a : {&w.s.rho, &w.s.v, &w.s.P}) a->setZero(p.size());
            return;
        }
        if (model.kernel_faces())
            plain::kernel_gradients(p, pair_list(w.pairs, p.x, p.h), kernel_of(model).W, w.g, w.s);   // (12.9)
        else
            plain::nearest_slopes(p, w.s);   // (12.2)
    }
    void half_step(const Particles& p, const Model& model, double dt, MeshlessWork& w) const override {
        plain::half_step(p, w.s, model.gamma, dt, w.q);   // (12.3)
    }
    void face_fluxes(const Particles& p, const Model& model, MeshlessWork& w) const override {
        if (model.kernel_faces())
            plain::kernel_face_rates(p, pair_list(w.pairs, p.x, p.h), kernel_of(model).W, w.g, w.q, w.s, model.godunov,
                                     model.gamma, w.f);   // (12.10), (12.11)
        else
            plain::nearest_face_rates(p, w.q, w.s, model.godunov.solver, model.gamma, w.f);   // (12.4)-(12.6)
    }
    void update(Particles& p, const Model& model, double dt, const MeshlessWork& w) const override {
        if (model.kernel_faces()) plain::kernel_update(p, w.f, dt);   // (12.5)
        else plain::nearest_update(p, w.f, dt);                        // (12.5), (12.6), (12.1)
    }
    double time_step(const Particles& p, const Model& model, MeshlessWork&) const override {
        return plain::cell_time_step(p, model.gamma, model.cfl);   // (12.7)
    }
};

}  // namespace

const MeshlessSteps& plain_meshless_steps() {
    static const PlainMeshless steps;
    return steps;
}

Run run_worksheet_tube(const Model& model, int N, Layout layout, const std::function<void(const Run&)>& at_output,
                       const Steps& steps) {
    const Run run = run_leapfrog(make_particles(lattice(regions(worksheet_tube), N, layout), model), model,
                                 worksheet_times, at_output, {}, steps);
    if (run.stopped) throw std::runtime_error(*run.stopped);
    return run;
}

}  // namespace sph
