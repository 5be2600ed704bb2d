// The tests' own checks, each with its tolerance stated the way the quantity
// is compared.
//
// doctest's Approx(want).epsilon(e) passes when |got - want| < e (1 +
// max(|got|, |want|)): for values below 1 that is an absolute tolerance of
// about e, so Approx(0.00189).epsilon(2e-5) accepts an error of 1 %. These
// say which kind of tolerance they mean, and print both values in full when
// they fail.
#pragma once

#include <doctest/doctest.h>

#include <cmath>
#include <cstdio>
#include <string>

namespace sph::test {

inline std::string compared(double got, double want, double difference, double allowed, const char* kind) {
    char s[200];
    std::snprintf(s, sizeof s, "got %.17g, want %.17g: %s difference %.3g, allowed %.3g", got, want, kind, difference,
                  allowed);
    return s;
}

}  // namespace sph::test

// |got - want| <= tol |want|.
#define CHECK_RELATIVE(got, want, tol)                                                                            \
    do {                                                                                                          \
        const double sph_got_ = (got), sph_want_ = (want), sph_tol_ = (tol);                                      \
        const double sph_rel_ = std::abs(sph_got_ - sph_want_) / std::abs(sph_want_);                             \
        INFO(#got " against " #want ": " << sph::test::compared(sph_got_, sph_want_, sph_rel_, sph_tol_, "relative")); \
        CHECK(std::abs(sph_got_ - sph_want_) <= sph_tol_ * std::abs(sph_want_));                                  \
    } while (false)

// |got - want| <= tol.
#define CHECK_ABSOLUTE(got, want, tol)                                                                            \
    do {                                                                                                          \
        const double sph_got_ = (got), sph_want_ = (want), sph_tol_ = (tol);                                      \
        const double sph_abs_ = std::abs(sph_got_ - sph_want_);                                                   \
        INFO(#got " against " #want ": " << sph::test::compared(sph_got_, sph_want_, sph_abs_, sph_tol_, "absolute")); \
        CHECK(sph_abs_ <= sph_tol_);                                                                              \
    } while (false)

// The same, stopping the test case at the first failure (for checks in a loop over particles).
#define REQUIRE_RELATIVE(got, want, tol)                                                                          \
    do {                                                                                                          \
        const double sph_got_ = (got), sph_want_ = (want), sph_tol_ = (tol);                                      \
        const double sph_rel_ = std::abs(sph_got_ - sph_want_) / std::abs(sph_want_);                             \
        INFO(#got " against " #want ": " << sph::test::compared(sph_got_, sph_want_, sph_rel_, sph_tol_, "relative")); \
        REQUIRE(std::abs(sph_got_ - sph_want_) <= sph_tol_ * std::abs(sph_want_));                                \
    } while (false)
