// The names of Model's choices (sph/model.hpp), as a scene file writes them
// and as messages and tests print them: each written here once. The scene
// loader's table of keys (scene/physics_keys.cpp) takes its choices from
// these, in this order (the order its messages list them in).
#pragma once

#include <span>

#include "sph/model.hpp"

namespace sph {

template <class E>
struct Named {
    const char* name;
    E value;
};

inline constexpr Named<Scheme> scheme_names[] = {{"sph", Scheme::sph}, {"gsph", Scheme::gsph}, {"mfm", Scheme::mfm}};
inline constexpr Named<Faces> faces_names[] = {{"nearest", Faces::nearest}, {"kernel", Faces::kernel}};
inline constexpr Named<RiemannSolver> riemann_names[] = {
    {"exact", RiemannSolver::exact}, {"hllc", RiemannSolver::hllc}, {"two_rarefaction", RiemannSolver::two_rarefaction}};
inline constexpr Named<TimeStep> time_step_names[] = {{"sound", TimeStep::sound}, {"signal", TimeStep::signal}};
inline constexpr Named<EnergyUpdate> energy_update_names[] = {{"euler", EnergyUpdate::euler},
                                                              {"trapezoid", EnergyUpdate::trapezoid}};
inline constexpr Named<EnergyEquation> energy_names[] = {{"pdv", EnergyEquation::pdv},
                                                         {"symmetric", EnergyEquation::symmetric}};
inline constexpr Named<Smoothing> smoothing_names[] = {
    {"adaptive", Smoothing::adaptive}, {"lagged", Smoothing::lagged}, {"fixed", Smoothing::fixed}, {"grad_h", Smoothing::grad_h}};
inline constexpr Named<Formulation> formulation_names[] = {{"density_energy", Formulation::density_energy},
                                                           {"pressure_energy", Formulation::pressure_energy}};
inline constexpr Named<ConductivityForm> conductivity_form_names[] = {
    {"price", ConductivityForm::price}, {"pressure_levelling", ConductivityForm::pressure_levelling}};
inline constexpr Named<Kernel> kernel_names[] = {{"m4", Kernel::m4}, {"wendland_c2", Kernel::wendland_c2}};
// "none" is lessons 01-02's only: a scene's ends are one of the other three.
inline constexpr Named<Boundary> boundary_names[] = {
    {"none", Boundary::none}, {"fixed", Boundary::fixed}, {"reflecting", Boundary::reflecting}, {"periodic", Boundary::periodic}};

// The names of an enum's values, picked by its type: names(Kernel{}).
constexpr std::span<const Named<Scheme>> names(Scheme) { return scheme_names; }
constexpr std::span<const Named<Faces>> names(Faces) { return faces_names; }
constexpr std::span<const Named<RiemannSolver>> names(RiemannSolver) { return riemann_names; }
constexpr std::span<const Named<TimeStep>> names(TimeStep) { return time_step_names; }
constexpr std::span<const Named<EnergyUpdate>> names(EnergyUpdate) { return energy_update_names; }
constexpr std::span<const Named<EnergyEquation>> names(EnergyEquation) { return energy_names; }
constexpr std::span<const Named<Smoothing>> names(Smoothing) { return smoothing_names; }
constexpr std::span<const Named<Kernel>> names(Kernel) { return kernel_names; }
constexpr std::span<const Named<Formulation>> names(Formulation) { return formulation_names; }
constexpr std::span<const Named<ConductivityForm>> names(ConductivityForm) { return conductivity_form_names; }
constexpr std::span<const Named<Boundary>> names(Boundary) { return boundary_names; }

// The name of one value: name(Kernel::m4) is "m4".
template <class E>
constexpr const char* name(E value) {
    for (const auto& n : names(E{}))
        if (n.value == value) return n.name;
    return "?";
}

}  // namespace sph
