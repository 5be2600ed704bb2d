#include "sph/riemann.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace sph {
namespace {

constexpr double newton_tolerance = 1e-12;   // relative change of p*
constexpr int newton_limit = 100;

// Toro's f_K (eqs. 4.6, 4.7): the velocity jump across the wave on side K,
// and its derivative in p if asked for.
double f_K(double gamma, double p, const Primitive& K, double c, double* derivative) {
    const double g = gamma;
    if (p > K.p) {   // shock
        const double A = 2.0 / ((g + 1.0) * K.rho), B = (g - 1.0) / (g + 1.0) * K.p;
        const double s = std::sqrt(A / (p + B));
        if (derivative) *derivative = s * (1.0 - 0.5 * (p - K.p) / (B + p));
        return (p - K.p) * s;
    }
    // rarefaction
    if (K.p == 0.0) {   // a side at zero pressure: the rarefaction reaches its escape speed
        if (derivative) *derivative = 0.0;
        return -2.0 * c / (g - 1.0);
    }
    const double ratio = p / K.p;
    if (derivative) *derivative = std::pow(ratio, -0.5 * (g + 1.0) / g) / (K.rho * c);
    return 2.0 * c / (g - 1.0) * (std::pow(ratio, 0.5 * (g - 1.0) / g) - 1.0);
}

}  // namespace

// Lesson 10 calls this for every pair of particles; lesson 03's class below
// for the curve it draws.
Star exact_star(double gamma, const Primitive& L, const Primitive& R, int* iterations) {
    const double cL = std::sqrt(gamma * L.p / L.rho), cR = std::sqrt(gamma * R.p / R.rho);
    const double du = R.u - L.u;
    // Pressure positivity (Toro's eq. 4.40): otherwise vacuum forms between
    // the two rarefactions, and there is no pressure between them.
    if (2.0 / (gamma - 1.0) * (cL + cR) <= du) {
        if (iterations) *iterations = 0;
        return {0.0, 0.5 * (L.u + R.u)};
    }
    // First guess: the two-rarefaction approximation (Toro's eq. 4.46), exact
    // when both waves are rarefactions and never negative.
    const double z = (gamma - 1.0) / (2.0 * gamma);
    double p = std::pow((cL + cR - 0.5 * (gamma - 1.0) * du) /
                            (cL / std::pow(std::max(L.p, 1e-300), z) + cR / std::pow(std::max(R.p, 1e-300), z)),
                        1.0 / z);
    p = std::max(p, 1e-300);
    int k = 1;
    for (; k <= newton_limit; ++k) {
        double dfL, dfR;
        const double fp = f_K(gamma, p, L, cL, &dfL) + f_K(gamma, p, R, cR, &dfR) + du;
        double next = p - fp / (dfL + dfR);
        // Keep iterates positive: halve instead of stepping past zero.
        if (!(next > 0.0)) next = 0.5 * p;
        const double change = 2.0 * std::abs(next - p) / (next + p);
        p = next;
        if (change < newton_tolerance) break;
    }
    if (iterations) *iterations = k;
    const double u = 0.5 * (L.u + R.u) + 0.5 * (f_K(gamma, p, R, cR, nullptr) - f_K(gamma, p, L, cL, nullptr));   // Toro 4.9
    return {p, u};
}

ExactRiemann::ExactRiemann(double gamma, Primitive left, Primitive right, double x0)
    : gamma_(gamma), x0_(x0), L_(left), R_(right) {
    if (!(gamma > 1.0)) throw std::invalid_argument("exact Riemann solver: gamma must exceed 1");
    for (const Primitive* s : {&L_, &R_})
        if (!(s->rho > 0.0) || !(s->p >= 0.0) || !std::isfinite(s->u) || !std::isfinite(s->p))
            throw std::invalid_argument("exact Riemann solver: need rho > 0, p >= 0 and finite states");
    cL_ = std::sqrt(gamma * L_.p / L_.rho);
    cR_ = std::sqrt(gamma * R_.p / R_.rho);
    const double du = R_.u - L_.u;
    // Pressure positivity (Toro's eq. 4.40): otherwise vacuum forms between
    // the two rarefactions.
    if (2.0 / (gamma - 1.0) * (cL_ + cR_) <= du)
        throw std::domain_error("exact Riemann solver: the states generate vacuum (2(c_L + c_R)/(gamma - 1) <= u_R - u_L)");

    const Star star = exact_star(gamma, L_, R_, &iterations_);
    if (iterations_ > newton_limit)
        throw std::runtime_error("exact Riemann solver: Newton did not converge in " + std::to_string(newton_limit) +
                                 " iterations");
    const double p = star.p;
    p_star_ = p;
    u_star_ = star.u;
    const double g = (gamma - 1.0) / (gamma + 1.0);
    auto rho_star = [&](const Primitive& K) {
        const double ratio = p / K.p;
        return ratio > 1.0 ? K.rho * (ratio + g) / (g * ratio + 1.0)   // behind a shock (4.50)
                           : K.rho * std::pow(ratio, 1.0 / gamma);     // behind a rarefaction (4.53)
    };
    rho_star_L_ = L_.p > 0.0 ? rho_star(L_) : 0.0;
    rho_star_R_ = R_.p > 0.0 ? rho_star(R_) : 0.0;
}

ExactRiemann::Waves ExactRiemann::waves() const {
    const double g = gamma_;
    Waves w{};
    w.contact = u_star_;
    if (p_star_ > L_.p) {
        w.left_head = w.left_tail = L_.u - cL_ * std::sqrt(0.5 * (g + 1.0) / g * p_star_ / L_.p + 0.5 * (g - 1.0) / g);
    } else {
        w.left_head = L_.u - cL_;
        w.left_tail = u_star_ - cL_ * std::pow(p_star_ / L_.p, 0.5 * (g - 1.0) / g);
    }
    if (p_star_ > R_.p) {
        w.right_head = w.right_tail = R_.u + cR_ * std::sqrt(0.5 * (g + 1.0) / g * p_star_ / R_.p + 0.5 * (g - 1.0) / g);
    } else {
        w.right_head = R_.u + cR_;
        w.right_tail = u_star_ + cR_ * std::pow(p_star_ / R_.p, 0.5 * (g - 1.0) / g);
    }
    return w;
}

ExactSample ExactRiemann::at_speed(double S) const {
    const double g = gamma_;
    const Waves w = waves();
    Primitive q;
    if (S <= u_star_) {   // left of the contact
        if (S <= w.left_head) q = L_;
        else if (S >= w.left_tail) q = {rho_star_L_, u_star_, p_star_};
        else {   // inside the left fan (Toro 4.56)
            const double b = 2.0 / (g + 1.0) + (g - 1.0) / ((g + 1.0) * cL_) * (L_.u - S);
            q = {L_.rho * std::pow(b, 2.0 / (g - 1.0)), 2.0 / (g + 1.0) * (cL_ + 0.5 * (g - 1.0) * L_.u + S),
                 L_.p * std::pow(b, 2.0 * g / (g - 1.0))};
        }
    } else {              // right of the contact
        if (S >= w.right_head) q = R_;
        else if (S <= w.right_tail) q = {rho_star_R_, u_star_, p_star_};
        else {   // inside the right fan (Toro 4.63)
            const double b = 2.0 / (g + 1.0) - (g - 1.0) / ((g + 1.0) * cR_) * (R_.u - S);
            q = {R_.rho * std::pow(b, 2.0 / (g - 1.0)), 2.0 / (g + 1.0) * (-cR_ + 0.5 * (g - 1.0) * R_.u + S),
                 R_.p * std::pow(b, 2.0 * g / (g - 1.0))};
        }
    }
    return {q.rho, q.u, q.p, q.p / ((g - 1.0) * q.rho)};
}

ExactSample ExactRiemann::sample(double x, double t) const {
    if (t <= 0.0) {
        const Primitive& q = x <= x0_ ? L_ : R_;
        return {q.rho, q.u, q.p, q.p / ((gamma_ - 1.0) * q.rho)};
    }
    return at_speed((x - x0_) / t);
}

}  // namespace sph
